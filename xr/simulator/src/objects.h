// Every OpenXR object the simulator hands out, and the table that maps handles to them. Handles
// are never reused, so a destroyed handle stays invalid (XR_ERROR_HANDLE_INVALID) instead of
// naming a newer object; destroying a parent destroys its children, as the specification says.
#pragma once

#include "devices.h"
#include "input_script.h"
#include "openxr_includes.h"
#include "settings.h"

#include "openxr_extensions.h"

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace mrc::xrsim {

class GlBinding;
class Compositor;
class DesktopWindow;
class FrameLog;
struct PassthroughWorld;

enum class Kind { Instance, Session, Space, Swapchain, ActionSet, Action, Passthrough, PassthroughLayer, DepthProvider, DepthSwapchain };

struct Object {
    explicit Object(Kind k) : kind(k) {}
    virtual ~Object() = default;
    Kind kind;
    std::uint64_t handle = 0;
    std::uint64_t parent = 0;  // 0 for instances
};

// One path string per XrPath, per instance (XrPath 0 is XR_NULL_PATH).
struct PathTable {
    std::vector<std::string> strings{""};
    std::unordered_map<std::string, XrPath> ids;
    XrPath intern(const std::string& s);
    const std::string* find(XrPath path) const;
};

struct Instance : Object {
    Instance() : Object(Kind::Instance) {}
    Settings settings;
    std::optional<InputScript> script;
    std::set<std::string> extensions;  // the enabled ones
    std::string application_name;
    PathTable paths;
    std::deque<XrEventDataBuffer> events;
    bool system_queried = false;
    // Asynchronous requests (anchors): run at the next xrPollEvent or xrWaitFrame, never in the call
    // that made them, as on a headset where they complete later.
    std::vector<std::function<void()>> pending;
    XrAsyncRequestIdFB next_request = 1;
    std::map<XrAsyncRequestIdFB, std::vector<XrSpaceQueryResultFB>> query_results;
    bool graphics_requirements_queried = false;
    std::uint64_t session = 0;  // the one session an instance may have at a time
    bool enabled(const char* extension) const { return extensions.count(extension) != 0; }
};

// The application's OpenGL binding, with a context of the runtime's own in the same share group.
struct SwapchainImageState { bool acquired = false, waited = false; };

struct Session : Object {
    Session();  // out of line: the members below are incomplete here
    ~Session() override;
    Instance* instance = nullptr;
    XrSessionState state = XR_SESSION_STATE_UNKNOWN;
    bool running = false;            // between xrBeginSession and xrEndSession
    bool exit_requested = false;
    bool loss_pending = false;
    XrViewConfigurationType view_configuration = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    std::unique_ptr<GlBinding> gl;
    std::unique_ptr<Compositor> compositor;
    std::unique_ptr<FrameLog> frame_log;
    std::unique_ptr<DesktopWindow> window;  // GLX applications on a desktop; destroyed before the binding
    std::chrono::steady_clock::time_point last_input;

    // The frame loop.
    std::chrono::steady_clock::time_point clock_start;
    XrTime time_origin_ns = 0;        // XrTime of frame 0's display
    std::uint64_t frames_waited = 0;  // xrWaitFrame calls that returned
    bool frame_waited = false;        // a wait not yet followed by xrBeginFrame
    bool frame_begun = false;         // a begin not yet followed by xrEndFrame
    std::uint64_t frame_index = 0;    // the frame xrBeginFrame started (its wait's number)
    XrTime last_predicted_ns = 0;
    std::uint64_t frames_ended = 0;

    DeviceState devices;              // where the head and controllers are this frame
    Eigen::Isometry3d local_in_stage = Eigen::Isometry3d::Identity();  // LOCAL's origin in STAGE
    std::vector<std::uint64_t> attached_action_sets;
    std::map<std::string, std::string> current_profile;  // "/user/hand/left" -> its interaction profile, once attached
    std::uint64_t last_sync_frame = ~0ull;

    // XR_FB_passthrough
    std::uint64_t passthrough = 0;
    std::shared_ptr<PassthroughWorld> world;  // the "real world" scene, loaded on first use
};

struct Space : Object {
    Space() : Object(Kind::Space) {}
    Session* session = nullptr;
    enum class Type { Reference, Action, Anchor } type = Type::Reference;
    XrReferenceSpaceType reference = XR_REFERENCE_SPACE_TYPE_LOCAL;
    std::uint64_t action = 0;   // Action spaces
    XrPath subaction = XR_NULL_PATH;
    XrPosef pose_in_space{{0, 0, 0, 1}, {0, 0, 0}};
    // Anchors (XR_FB_spatial_entity): where the anchor is in STAGE, its UUID and components.
    std::string uuid;
    bool locatable = true, storable = true;
    bool status_pending = false;
};

struct Swapchain : Object {
    Swapchain() : Object(Kind::Swapchain) {}
    ~Swapchain() override;
    Session* session = nullptr;
    XrSwapchainCreateInfo info{};
    std::uint32_t target = 0;  // GL_TEXTURE_2D or GL_TEXTURE_2D_ARRAY
    std::vector<std::uint32_t> textures;
    std::vector<SwapchainImageState> images;
    std::deque<std::uint32_t> acquired_order;  // images acquired and not yet released, oldest first
    std::uint32_t next_acquire = 0;
    std::optional<std::uint32_t> last_released;
    std::vector<void*> release_fences;  // GLsync per image, set at release in the application's context
    bool is_depth = false;
};

struct ActionSet : Object {
    ActionSet() : Object(Kind::ActionSet) {}
    Instance* instance = nullptr;
    std::string name, localized_name;
    std::uint32_t priority = 0;
    bool attached = false;
    std::vector<std::uint64_t> actions;
};

struct Action : Object {
    Action() : Object(Kind::Action) {}
    ActionSet* set = nullptr;
    std::string name, localized_name;
    XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
    std::vector<XrPath> subactions;
    // Suggested bindings per interaction profile: binding path strings.
    std::map<std::string, std::vector<std::string>> bindings;
    // Last synced state per subaction path string ("" = any).
    struct State {
        bool active = false;
        bool b = false;
        float f = 0.f;
        Eigen::Vector2f v = Eigen::Vector2f::Zero();
        bool changed = false;
        XrTime last_change = 0;
    };
    std::map<std::string, State> states;
};

struct Passthrough : Object {
    Passthrough() : Object(Kind::Passthrough) {}
    Session* session = nullptr;
    bool running = false;
};

struct PassthroughLayer : Object {
    PassthroughLayer() : Object(Kind::PassthroughLayer) {}
    Passthrough* passthrough = nullptr;
    bool running = false;
    float opacity = 1.f;  // XrPassthroughStyleFB::textureOpacityFactor
    Eigen::Vector4f edge_colour = Eigen::Vector4f::Zero();
};

class Registry {
public:
    std::uint64_t add(std::unique_ptr<Object> object, std::uint64_t parent);
    Object* find(std::uint64_t handle) const;
    template <class T>
    T* get(std::uint64_t handle, Kind kind) const {
        Object* o = find(handle);
        return o && o->kind == kind ? static_cast<T*>(o) : nullptr;
    }
    void destroy(std::uint64_t handle);  // and its children, children first
    std::vector<Object*> children(std::uint64_t parent, Kind kind) const;

private:
    std::unordered_map<std::uint64_t, std::unique_ptr<Object>> objects_;
    std::uint64_t next_ = 0x5100;  // never 0, never reused
};

// The process-wide state: every API call holds the lock for its whole duration.
struct Runtime {
    std::recursive_mutex mutex;
    Registry registry;
};
Runtime& runtime();

template <class Handle>
std::uint64_t id(Handle h) { return reinterpret_cast<std::uint64_t>(h); }
template <class Handle>
Handle handleOf(std::uint64_t v) { return reinterpret_cast<Handle>(v); }

// Writes a message the user can read to stderr, prefixed with the runtime's name.
void logError(const std::string& message);

// Queues an event on the instance (drops the oldest beyond the specification's minimum queue).
void pushEvent(Instance& instance, const XrEventDataBuffer& event);

}  // namespace mrc::xrsim
