#include "headset_program.h"

// Qt (the study panel) before the X11 headers of the platform: theirs are macros Qt uses as names.
#include "study_panel.h"
#include "study_session.h"

#include "comparison_input.h"
#include "depth_capture.h"
#include "eye_target.h"
#include "hud.h"
#include "openxr_util.h"
#include "spatial_anchor.h"
#include "openxr_extensions.h"
#include "platform.h"
#include "session_log.h"
#include "slider.h"
#include "studio_link.h"
#include "viewpoint_capture.h"

#include "mrc/render/camera.h"
#include "mrc/render/renderer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <thread>
#include <variant>
#include <vector>

namespace mrc::xr {

namespace {

std::atomic<bool> g_stop_requested{false};

}  // namespace

void requestHeadsetStop() { g_stop_requested.store(true); }

HeadsetResult runHeadsetSession(HeadsetOptions options) {
    HeadsetResult result;
    g_stop_requested.store(false);
    std::unique_ptr<StudioLink> studio;
    if (!options.studio_socket.empty()) studio = std::make_unique<StudioLink>(options.studio_socket);
    SessionLog log(options.log);
    if (studio) log.setTee([&studio](const std::string& line) { studio->send(line); });
    for (const std::string& problem : options.content.problems) {
        std::cerr << "mrcompare-xr: " << problem << "\n";
        log.write({{"kind", "problem"}, {"message", problem}});
    }
    if (options.study) {
        try {
            options.study->begin(options.log.string());
        } catch (const std::exception& e) {
            log.write({{"kind", "problem"}, {"message", std::string("the session is not recorded in the study: ") + e.what()}});
        }
    }
    if (options.content.reconstructions.empty() && !options.preview) {
        result.ended = "no reconstruction could be read";
        log.write({{"kind", "end"}, {"reason", result.ended}});
        return result;
    }
    XrInstance instance = XR_NULL_HANDLE;
    std::unique_ptr<Platform> platform;
    std::unique_ptr<render::Renderer> renderer;
    EyeTarget target;
    try {
        platform = std::make_unique<Platform>();
        const bool fb_passthrough = offered(XR_FB_PASSTHROUGH_EXTENSION_NAME);
        const bool anchors = offered(XR_FB_SPATIAL_ENTITY_EXTENSION_NAME) && offered(XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME) &&
                             offered(XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME);
        std::vector<const char*> extensions = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME};
        if (fb_passthrough) extensions.push_back(XR_FB_PASSTHROUGH_EXTENSION_NAME);
        if (anchors)
            for (const char* e : {XR_FB_SPATIAL_ENTITY_EXTENSION_NAME, XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME, XR_FB_SPATIAL_ENTITY_QUERY_EXTENSION_NAME})
                extensions.push_back(e);
        const bool depth = offered(XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME);
        if (depth) extensions.push_back(XR_META_ENVIRONMENT_DEPTH_EXTENSION_NAME);
        XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
        std::strcpy(info.applicationInfo.applicationName, "mrcompare-xr");
        std::strcpy(info.applicationInfo.engineName, "MR-Compare");
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);  // the 1.0.20 loader refuses 1.1
        info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
        info.enabledExtensionNames = extensions.data();
        check(instance, xrCreateInstance(&info, &instance), "xrCreateInstance (is an OpenXR runtime active?)");
        XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
        system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        XrSystemId system = XR_NULL_SYSTEM_ID;
        check(instance, xrGetSystem(instance, &system_info, &system), "xrGetSystem (is the headset connected?)");
        uint32_t count = 0;
        std::vector<XrEnvironmentBlendMode> modes(8);
        check(instance, xrEnumerateEnvironmentBlendModes(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 8, &count, modes.data()),
              "xrEnumerateEnvironmentBlendModes");
        modes.resize(count);
        const bool alpha_blend = std::find(modes.begin(), modes.end(), XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND) != modes.end();
        const XrEnvironmentBlendMode blend =
            !fb_passthrough && alpha_blend ? XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND : XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        const bool stand_in = !fb_passthrough && !alpha_blend;
        result.composition = fb_passthrough         ? "XR_FB_passthrough"
                             : alpha_blend          ? "ALPHA_BLEND"
                             : options.content.scan.empty() ? "none"
                                                            : "scan stand-in";
        if (stand_in) {
            const std::string line = options.content.scan.empty()
                                         ? "this runtime has no passthrough and no scan was given: the room is not shown"
                                         : "this runtime has no passthrough: the scan stands in for the room";
            std::cout << "mrcompare-xr: " << line << "\n";
            log.write({{"kind", "problem"}, {"message", line}});
        }
        std::array<XrViewConfigurationView, 2> config{{{XR_TYPE_VIEW_CONFIGURATION_VIEW}, {XR_TYPE_VIEW_CONFIGURATION_VIEW}}};
        check(instance, xrEnumerateViewConfigurationViews(instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, config.data()),
              "xrEnumerateViewConfigurationViews");
        XrGraphicsRequirementsOpenGLKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR};
        check(instance, function<PFN_xrGetOpenGLGraphicsRequirementsKHR>(instance, "xrGetOpenGLGraphicsRequirementsKHR")(instance, system, &requirements),
              "xrGetOpenGLGraphicsRequirementsKHR");
        if (XR_MAKE_VERSION(4, 5, 0) < requirements.minApiVersionSupported)
            throw XrFailure("the runtime needs a newer OpenGL than 4.5", XR_ERROR_GRAPHICS_DEVICE_INVALID);
        const Platform::GraphicsBinding binding = platform->binding();
        XrSessionCreateInfo session_info{XR_TYPE_SESSION_CREATE_INFO};
        session_info.next = &binding;
        session_info.systemId = system;
        XrSession session = XR_NULL_HANDLE;
        check(instance, xrCreateSession(instance, &session_info, &session), "xrCreateSession");
        // STAGE is the scan's frame (a Quest scan is taken in it); LOCAL where a runtime has no stage.
        XrReferenceSpaceCreateInfo space_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
        space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
        space_info.poseInReferenceSpace.orientation.w = 1.f;
        XrSpace world = XR_NULL_HANDLE;
        if (XR_FAILED(xrCreateReferenceSpace(session, &space_info, &world))) {
            space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
            check(instance, xrCreateReferenceSpace(session, &space_info, &world), "xrCreateReferenceSpace");
        }
        Actions actions = makeActions(instance);
        XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
        attach.countActionSets = 1;
        attach.actionSets = &actions.set;
        check(instance, xrAttachSessionActionSets(session, &attach), "xrAttachSessionActionSets");
        XrActionSpaceCreateInfo action_space{XR_TYPE_ACTION_SPACE_CREATE_INFO};
        action_space.action = actions.slider_pose;
        action_space.poseInActionSpace.orientation.w = 1.f;
        check(instance, xrCreateActionSpace(session, &action_space, &actions.slider_space), "xrCreateActionSpace");
        action_space.action = actions.pointer_pose;
        check(instance, xrCreateActionSpace(session, &action_space, &actions.pointer_space), "xrCreateActionSpace");

        XrPassthroughLayerFB passthrough_layer = XR_NULL_HANDLE;
        if (fb_passthrough) {
            XrPassthroughCreateInfoFB p{XR_TYPE_PASSTHROUGH_CREATE_INFO_FB};
            p.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
            XrPassthroughFB passthrough = XR_NULL_HANDLE;
            check(instance, function<PFN_xrCreatePassthroughFB>(instance, "xrCreatePassthroughFB")(session, &p, &passthrough), "xrCreatePassthroughFB");
            XrPassthroughLayerCreateInfoFB l{XR_TYPE_PASSTHROUGH_LAYER_CREATE_INFO_FB};
            l.passthrough = passthrough;
            l.flags = XR_PASSTHROUGH_IS_RUNNING_AT_CREATION_BIT_FB;
            l.purpose = XR_PASSTHROUGH_LAYER_PURPOSE_RECONSTRUCTION_FB;
            check(instance, function<PFN_xrCreatePassthroughLayerFB>(instance, "xrCreatePassthroughLayerFB")(session, &l, &passthrough_layer),
                  "xrCreatePassthroughLayerFB");
        }

        // The frame the content hangs in: STAGE, or the spatial anchor the transform is anchored to.
        Eigen::Isometry3d content_frame = Eigen::Isometry3d::Identity();
        std::vector<std::string> headset_problems;  // the latest shows on the HUD
        auto problem = [&](const std::string& line) {
            std::cout << "mrcompare-xr: " << line << "\n" << std::flush;
            log.write({{"kind", "problem"}, {"message", line}});
            headset_problems.push_back(line);
        };
        SpatialAnchor anchor(instance, session, world, anchors, log, problem);
        if (!options.content.anchor_uuid.empty()) anchor.find(options.content.anchor_uuid);

        std::unique_ptr<DepthCapture> capture;
        bool scan_was = false;
        if (depth) {
            try {
                capture = std::make_unique<DepthCapture>(instance, session);
            } catch (const std::exception& e) {
                problem(std::string("no on-the-fly scanning: ") + e.what());
            }
        }

        // Content, uploaded once; switching shows another object.
        renderer = std::make_unique<render::Renderer>();
        std::vector<render::ObjectId> objects;
        for (const ContentItem& item : options.content.reconstructions) {
            const render::ObjectId id = std::visit([&](const auto& data) { return renderer->upload(data); }, *item.data);
            renderer->setModelTransform(id, item.model_to_stage);
            renderer->setVisible(id, objects.empty());
            objects.push_back(id);
        }
        std::optional<render::ObjectId> scan_object;
        if (stand_in && !options.content.scan.empty()) {
            scan_object = std::visit([&](const auto& data) { return renderer->upload(data); }, *options.content.scan[0].data);
            renderer->setLayer(*scan_object, render::Layer::Revealed);
        }
        std::size_t current = 0;
        Slider slider;
        // Everything hangs in the content frame: STAGE, the anchor, or where "re-centre here" put it.
        auto placeContent = [&] {
            for (std::size_t i = 0; i < objects.size(); ++i)
                renderer->setModelTransform(objects[i], content_frame.matrix() * options.content.reconstructions[i].model_to_stage);
            if (scan_object) renderer->setModelTransform(*scan_object, content_frame.matrix() * options.content.scan[0].model_to_stage);
        };
        // Only the current reconstruction is drawn (none while interchange shows the room).
        auto showCurrent = [&] {
            for (std::size_t i = 0; i < objects.size(); ++i) renderer->setVisible(objects[i], i == current && slider.reconstructionVisible());
        };
        const int eye_width = static_cast<int>(config[0].recommendedImageRectWidth);
        const int eye_height = static_cast<int>(config[0].recommendedImageRectHeight);
        target = makeEyeTarget(instance, session, eye_width, eye_height);
        std::unique_ptr<Hud> hud;
        XrSpace view_space = XR_NULL_HANDLE;
        if (options.hud) {
            XrReferenceSpaceCreateInfo view_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
            view_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
            view_info.poseInReferenceSpace.orientation.w = 1.f;
            check(instance, xrCreateReferenceSpace(session, &view_info, &view_space), "xrCreateReferenceSpace (VIEW)");
            hud = std::make_unique<Hud>(instance, session, view_space);
        }
        std::unique_ptr<StudyPanel> panel;
        if (options.study) panel = std::make_unique<StudyPanel>(*options.study, session, world, options.language, log, problem);
        const std::filesystem::path viewpoints_file =
            !options.viewpoints_file.empty() ? options.viewpoints_file
            : !options.log.empty()           ? options.log.parent_path() / (options.log.stem().string() + "-viewpoints.json")
                                             : std::filesystem::path("viewpoints.json");
        ViewpointCapture viewpoints(viewpoints_file, options.viewpoint_hold_s);
        std::string viewpoint_asked_by;  // "headset" or "studio" on the frame a viewpoint was asked for
        Eigen::Isometry3d head_pose = Eigen::Isometry3d::Identity();
        nlohmann::json session_line = {{"kind", "session"}, {"composition", result.composition}, {"eye_size", {eye_width, eye_height}},
                                       {"reconstructions", [&] {
                                            nlohmann::json list = nlohmann::json::array();
                                            for (const auto& r : options.content.reconstructions) list.push_back(r.path);
                                            return list;
                                        }()}};
        if (options.study) {
            session_line["participant"] = options.study->participant();
            session_line["room"] = options.study->room();
            session_line["conditions"] = options.study->conditions();  // index i shows conditions[i]
        }
        log.write(session_line);
        // The studio reads these lines (HeadsetLauncher): waiting until the runtime says READY (the
        // headset is worn), then showing.
        std::cout << "Waiting for the headset (put it on)...\n" << std::flush;
        bool announced = false;

        bool running = false, done = false;
        auto last_frame = std::chrono::steady_clock::now();
        auto last_pose_log = last_frame - std::chrono::seconds(1);
        while (!done) {
            XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
            while (xrPollEvent(instance, &event) == XR_SUCCESS) {
                if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
                    const auto state = reinterpret_cast<XrEventDataSessionStateChanged*>(&event)->state;
                    log.write({{"kind", "state"}, {"state", static_cast<int>(state)}});
                    if (state == XR_SESSION_STATE_READY) {
                        if (!announced) {
                            std::cout << "Showing " << (objects.empty() ? std::string("the room") : options.content.reconstructions[current].name)
                                      << " (" << result.composition
                                      << "); the left controller moves the slider, X inverts, Y changes the mode, A / B switch "
                                         "reconstructions.\n"
                                      << std::flush;
                            announced = true;
                        }
                        XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
                        begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                        check(instance, xrBeginSession(session, &begin), "xrBeginSession");
                        running = true;
                    } else if (state == XR_SESSION_STATE_STOPPING) {
                        check(instance, xrEndSession(session), "xrEndSession");
                        running = false;
                    } else if (state == XR_SESSION_STATE_EXITING) {
                        done = true;
                        result.ended = "the user left";
                    } else if (state == XR_SESSION_STATE_LOSS_PENDING) {
                        done = true;
                        result.ended = "the runtime lost the session (headset disconnected?)";
                    }
                } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
                    done = true;
                    result.ended = "the OpenXR runtime is going away";
                } else {
                    anchor.handleEvent(event);
                }
                event = {XR_TYPE_EVENT_DATA_BUFFER};
            }
            platform->processMessages();  // Windows: the studio's Stop arrives as WM_CLOSE
            if (g_stop_requested.exchange(false)) {
                log.write({{"kind", "stop"}, {"reason", "asked to stop (the studio's Stop, SIGTERM or Ctrl+C)"}});
                if (running) check(instance, xrRequestExitSession(session), "xrRequestExitSession");
                else {
                    done = true;
                    result.ended = "the user left";
                }
            }
            if (!running || done) {
                if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(10));  // IDLE: the headset is not worn
                continue;
            }
            XrFrameState frame{XR_TYPE_FRAME_STATE};
            const XrResult waited = xrWaitFrame(session, nullptr, &frame);
            if (waited == XR_ERROR_SESSION_LOST || waited == XR_SESSION_LOSS_PENDING) continue;  // the event says so next
            check(instance, waited, "xrWaitFrame");
            check(instance, xrBeginFrame(session, nullptr), "xrBeginFrame");
            if (options.create_anchor) anchor.createAtOrigin(frame.predictedDisplayTime);
            if (const auto located = anchor.locate(frame.predictedDisplayTime)) {
                if (!located->isApprox(content_frame) || !result.anchored) {
                    content_frame = *located;
                    placeContent();
                }
                result.anchored = true;
            }
            const auto now = std::chrono::steady_clock::now();
            const double dt = std::min(0.1, std::chrono::duration<double>(now - last_frame).count());
            last_frame = now;

            // Input: the slider hand, its stick and buttons; A / B step through the reconstructions.
            XrActiveActionSet active{actions.set, XR_NULL_PATH};
            XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
            sync.countActiveActionSets = 1;
            sync.activeActionSets = &active;
            const bool focused = xrSyncActions(session, &sync) == XR_SUCCESS;
            XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
            locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
            locate.displayTime = frame.predictedDisplayTime;
            locate.space = world;
            XrViewState view_state{XR_TYPE_VIEW_STATE};
            std::array<XrView, 2> views{{{XR_TYPE_VIEW}, {XR_TYPE_VIEW}}};
            check(instance, xrLocateViews(session, &locate, &view_state, 2, &count, views.data()), "xrLocateViews");
            SliderInput input;
            input.dt_s = dt;
            input.head_in_stage = 0.5 * (isometry(views[0].pose).translation() + isometry(views[1].pose).translation());
            head_pose = isometry(views[0].pose);
            head_pose.translation() = input.head_in_stage;
            XrSpaceLocation hand{XR_TYPE_SPACE_LOCATION};
            if (XR_SUCCEEDED(xrLocateSpace(actions.slider_space, world, frame.predictedDisplayTime, &hand)) &&
                (hand.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT)) {
                input.hand_tracked = true;
                input.hand_in_stage = isometry(hand.pose);
            }
            if (focused) {
                XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
                get.action = actions.stick;
                XrActionStateVector2f stick{XR_TYPE_ACTION_STATE_VECTOR2F};
                if (XR_SUCCEEDED(xrGetActionStateVector2f(session, &get, &stick)) && stick.isActive) input.stick_y = stick.currentState.y;
                input.invert_pressed = pressed(session, actions.invert, actions.invert_was);
                input.mode_pressed = pressed(session, actions.mode, actions.mode_was);
                // Re-centre here (no anchor to hang from): the scan's origin goes to the feet, turned to the heading.
                if (pressed(session, actions.recenter, actions.recenter_was) && !anchor.found()) {
                    Eigen::Vector3d forward = isometry(views[0].pose).rotation() * Eigen::Vector3d(0, 0, -1);
                    forward.y() = 0;
                    const double yaw = forward.squaredNorm() > 1e-8 ? std::atan2(-forward.x(), -forward.z()) : 0.0;
                    content_frame = Eigen::Isometry3d::Identity();
                    content_frame.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
                    content_frame.translation() = Eigen::Vector3d(input.head_in_stage.x(), 0.0, input.head_in_stage.z());
                    placeContent();
                    log.write({{"kind", "recenter"}, {"content_frame", poseJson(content_frame)}});
                }
                // Hold the right trigger to scan; on release the scan registers the shown reconstruction.
                XrActionStateGetInfo scan_get{XR_TYPE_ACTION_STATE_GET_INFO};
                scan_get.action = actions.scan;
                XrActionStateBoolean scan_state{XR_TYPE_ACTION_STATE_BOOLEAN};
                const bool trigger_held = XR_SUCCEEDED(xrGetActionStateBoolean(session, &scan_get, &scan_state)) && scan_state.isActive &&
                                          scan_state.currentState;
                // While the questionnaire panel is open the trigger selects on it instead of scanning.
                if (panel && pressed(session, actions.questionnaire, actions.questionnaire_was))
                    panel->setOpen(!panel->isOpen(), head_pose, "participant");
                if (pressed(session, actions.viewpoint, actions.viewpoint_was)) viewpoint_asked_by = "headset";
                if (panel) panel->poll();
                if (panel && panel->isOpen() && !viewpoints.holding()) {  // the panel is hidden in a viewpoint's window
                    std::optional<Eigen::Isometry3d> pointer;
                    XrSpaceLocation aim{XR_TYPE_SPACE_LOCATION};
                    if (XR_SUCCEEDED(xrLocateSpace(actions.pointer_space, world, frame.predictedDisplayTime, &aim)) &&
                        (aim.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT) && (aim.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT))
                        pointer = isometry(aim.pose);
                    if (const auto pick = panel->update(pointer, trigger_held && !scan_was, current); pick && *pick != current && *pick < objects.size()) {
                        current = *pick;
                        showCurrent();
                        log.write({{"kind", "switch"}, {"reconstruction", options.content.reconstructions[current].path}, {"index", current},
                                   {"by", "panel"}});
                    }
                }
                // The trigger of the headset's screenshot gesture does not start a scan in a viewpoint's window.
                const bool scan_held = trigger_held && !(panel && panel->isOpen()) && !viewpoints.holding();
                if (capture && scan_held && !scan_was && !capture->registering()) {
                    capture->begin();
                    log.write({{"kind", "scan"}, {"state", "started"}});
                } else if (capture && !scan_held && scan_was && capture->scanning() && objects.empty()) {
                    capture->finish(options.scan_folder, nullptr);  // written; nothing to register
                    log.write({{"kind", "scan"}, {"state", "written"}});
                } else if (capture && !scan_held && scan_was && capture->scanning()) {
                    capture->finish(options.scan_folder, options.content.reconstructions[current].data);
                    log.write({{"kind", "scan"}, {"state", "registering"}, {"reconstruction", options.content.reconstructions[current].path}});
                }
                scan_was = trigger_held;
                const bool next = pressed(session, actions.next, actions.next_was);
                const bool previous = pressed(session, actions.previous, actions.previous_was);
                if ((next || previous) && !objects.empty()) {
                    const std::size_t n = objects.size();
                    current = next ? (current + 1) % n : (current + n - 1) % n;
                    showCurrent();
                    log.write({{"kind", "switch"}, {"reconstruction", options.content.reconstructions[current].path}, {"index", current}});
                }
            }
            if (studio) {
                if (const std::string notice = studio->takeNotice(); !notice.empty()) {
                    std::cout << "mrcompare-xr: " << notice << "\n" << std::flush;
                    log.write({{"kind", "problem"}, {"message", notice}});
                }
                for (const nlohmann::json& c : studio->takeCommands()) {
                    const std::string command = c.value("command", "");
                    const std::size_t n = std::max<std::size_t>(1, objects.size());
                    std::optional<std::size_t> show;
                    if (command == "show" && c.contains("index") && c["index"].is_number_unsigned() && c["index"].get<std::size_t>() < n)
                        show = c["index"].get<std::size_t>();
                    else if (command == "next") show = (current + 1) % n;
                    else if (command == "previous") show = (current + n - 1) % n;
                    else if (command == "invert") input.invert_pressed = true;
                    else if (command == "mode") {
                        const std::string wanted = c.value("mode", "");
                        for (SliderMode m : {SliderMode::Hemisphere, SliderMode::MiniWindow, SliderMode::Interchange, SliderMode::Opacity})
                            if (sliderModeName(m) == wanted && m != slider.mode) {
                                slider.mode = m;
                                slider.shape_changed = true;
                            }
                    } else if (command == "questionnaire" && panel) {
                        panel->setOpen(c.value("open", !panel->isOpen()), head_pose, "studio");
                    } else if (command == "viewpoint") {
                        viewpoint_asked_by = "studio";
                    } else if (command == "stop") requestHeadsetStop();
                    else log.write({{"kind", "problem"}, {"message", "the studio sent an unknown command: " + c.dump()}});
                    if (show && *show != current && *show < objects.size()) {
                        current = *show;
                        showCurrent();
                        log.write({{"kind", "switch"}, {"reconstruction", options.content.reconstructions[current].path}, {"index", current},
                                   {"by", "studio"}});
                    }
                }
            }
            const SliderMode mode_before = slider.mode;
            const bool inverted_before = slider.inverted;
            slider.update(input);
            if (slider.mode != mode_before || slider.inverted != inverted_before)
                log.write({{"kind", "slider"}, {"mode", sliderModeName(slider.mode)}, {"inverted", slider.inverted}});
            if (slider.shape_changed) {
                if (auto mask = slider.mask()) renderer->setMaskLayer(*mask);
                else renderer->clearMaskLayer();
                slider.shape_changed = false;
                const render::Layer layer = slider.reconstructionOnRevealedLayer() ? render::Layer::Revealed : render::Layer::Reconstruction;
                for (render::ObjectId id : objects) renderer->setLayer(id, layer);
                showCurrent();
            } else if (slider.hasMask()) {
                renderer->setMaskPose(slider.pose.matrix());
            }

            std::size_t scan_points = 0;
            if (capture) {
                scan_points = capture->update(world, frame.predictedDisplayTime);
                if (auto outcome = capture->takeOutcome()) {
                    const auto& r = outcome->result;
                    nlohmann::json line = {{"kind", "scan"}, {"state", "done"}, {"file", outcome->file.string()},
                                           {"quest_file", outcome->quest_file.string()}, {"points", outcome->points}};
                    if (!outcome->error.empty()) {
                        line["error"] = outcome->error;
                        problem("the new scan could not be used: " + outcome->error);
                    } else if (!outcome->registered) {
                        headset_problems.push_back("scan written: " + outcome->file.filename().string());
                    } else {
                        line["verdict"] = mrc::verdictStatus(r.validity);
                        line["fitness"] = r.fitness;
                        line["inlier_rmse_m"] = r.inlier_rmse_m;
                        line["transform"] = mrc::toJson(r.transform);
                        if (r.validity.valid) {
                            // The scan was taken in STAGE: the reconstruction goes where it registered.
                            options.content.reconstructions[current].model_to_stage = r.transform.matrix();
                            placeContent();
                            char text[128];
                            std::snprintf(text, sizeof text, "registered to the new scan: %.0f %% within 5 cm, %.1f cm RMS", 100.0 * r.fitness,
                                          100.0 * r.inlier_rmse_m);
                            headset_problems.push_back(text);
                        } else {
                            problem(std::string("the new scan did not register (") + mrc::verdictStatus(r.validity) +
                                    (r.validity.reasons.empty() ? std::string() : ": " + r.validity.reasons.front().text()) + "); the pose stays");
                        }
                    }
                    log.write(line);
                }
            }
            if (!viewpoint_asked_by.empty() && !viewpoints.holding()) {
                if (!viewpoints.unusable().empty()) problem(viewpoints.unusable());
                else if (stand_in) problem("this runtime has no see-through view: an evaluation viewpoint needs passthrough");
                else if (capture && capture->scanning()) problem("release the trigger to finish the scan, then capture the viewpoint");
                else {
                    const std::string name = viewpoints.begin(views, content_frame, frame.predictedDisplayTime, eye_width, eye_height,
                                                              objects.empty() ? std::string() : options.content.reconstructions[current].path);
                    pulse(session, actions);
                    log.write({{"kind", "viewpoint"}, {"state", "started"}, {"name", name}, {"by", viewpoint_asked_by}});
                    std::printf("mrcompare-xr: %s: passthrough alone for %.1f s: take the headset's screenshot now\n", name.c_str(),
                                options.viewpoint_hold_s);
                    std::fflush(stdout);
                }
            }
            viewpoint_asked_by.clear();
            if (const auto recorded = viewpoints.update(views, frame.predictedDisplayTime)) {
                pulse(session, actions);
                const bool steady = eval::isSteady(*recorded);
                log.write({{"kind", "viewpoint"}, {"state", "recorded"}, {"name", recorded->name}, {"file", viewpoints.file().string()},
                           {"moved_m", recorded->moved_m}, {"turned_deg", recorded->turned_deg}, {"steady", steady}});
                char text[160];
                if (steady) std::snprintf(text, sizeof text, "%s recorded (%s)", recorded->name.c_str(), viewpoints.file().filename().string().c_str());
                else
                    std::snprintf(text, sizeof text, "%s: you moved %.1f cm / %.1f deg during it: take it again", recorded->name.c_str(),
                                  100.0 * recorded->moved_m, recorded->turned_deg);
                std::cout << "mrcompare-xr: " << text << "\n" << std::flush;
                headset_problems.push_back(text);
            }
            if (const auto error = viewpoints.takeWriteError()) problem(*error);
            // A viewpoint's window shows the room alone, so the headset's screenshot is a see-through image.
            const bool passthrough_alone = viewpoints.holding();
            std::vector<const XrCompositionLayerBaseHeader*> layers;
            XrCompositionLayerPassthroughFB pt{XR_TYPE_COMPOSITION_LAYER_PASSTHROUGH_FB};
            XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
            std::array<XrCompositionLayerProjectionView, 2> projection_views{};
            const auto render_start = std::chrono::steady_clock::now();
            if (frame.shouldRender) {
                uint32_t index = 0;
                check(instance, xrAcquireSwapchainImage(target.swapchain, nullptr, &index), "xrAcquireSwapchainImage");
                XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
                wait.timeout = XR_INFINITE_DURATION;
                check(instance, xrWaitSwapchainImage(target.swapchain, &wait), "xrWaitSwapchainImage");
                glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.images[index].image, 0);
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, target.depth, 0);
                glDisable(GL_FRAMEBUFFER_SRGB);  // the renderer's values are sRGB-encoded already: store them as they are
                glViewport(0, 0, 2 * eye_width, eye_height);
                glClearColor(0.f, 0.f, 0.f, stand_in ? 1.f : 0.f);  // transparent where the room shows through
                glClearDepth(1.0);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                std::array<render::View, 2> render_views;
                for (int eye : {0, 1}) {
                    const XrFovf& f = views[eye].fov;
                    render_views[eye].view = isometry(views[eye].pose).inverse().matrix();
                    render_views[eye].projection = render::perspectiveFromFov(f.angleLeft, f.angleRight, f.angleDown, f.angleUp, 0.05, 100.0);
                    render_views[eye].viewport = {eye * eye_width, 0, eye_width, eye_height};
                    projection_views[eye] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
                    projection_views[eye].pose = views[eye].pose;
                    projection_views[eye].fov = views[eye].fov;
                    projection_views[eye].subImage.swapchain = target.swapchain;
                    projection_views[eye].subImage.imageRect = {{eye * eye_width, 0}, {eye_width, eye_height}};
                }
                if (!passthrough_alone) renderer->render(render_views);
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                check(instance, xrReleaseSwapchainImage(target.swapchain, nullptr), "xrReleaseSwapchainImage");
                projection.space = world;
                projection.viewCount = 2;
                projection.views = projection_views.data();
                projection.layerFlags = XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT;  // the renderer writes premultiplied alpha
                if (passthrough_layer) {
                    pt.layerHandle = passthrough_layer;
                    layers.push_back(reinterpret_cast<XrCompositionLayerBaseHeader*>(&pt));
                }
                layers.push_back(reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection));
                if (hud && !passthrough_alone && !(panel && panel->isOpen())) {  // the panel says which reconstruction is shown
                    std::string mode = sliderModeName(slider.mode);
                    if (slider.mode == SliderMode::Hemisphere || slider.mode == SliderMode::MiniWindow) {
                        char radius[32];
                        std::snprintf(radius, sizeof radius, ", %.2f m", slider.radius_m);
                        mode += radius;
                    } else if (slider.mode == SliderMode::Opacity) {
                        mode += ", " + std::to_string(static_cast<int>(std::lround(slider.opacity * 100))) + " %";
                    }
                    if (slider.inverted && slider.mode != SliderMode::Opacity) mode += slider.mode == SliderMode::Interchange ? ": the room" : ", inverted";
                    std::vector<std::string> lines = {
                        objects.empty() ? std::string("passthrough preview: no reconstruction")
                                        : std::string(1, static_cast<char>('A' + current % 26)) +
                                              (options.study ? std::string() : "  " + options.content.reconstructions[current].name) +  // blind in a study
                                              "  (" + std::to_string(current + 1) + "/" + std::to_string(objects.size()) + ")",
                        mode};
                    if (capture && capture->scanning()) lines.push_back("scanning: " + std::to_string(scan_points) + " points (release to register)");
                    else if (capture && capture->registering()) lines.push_back("registering to the new scan...");
                    else if (stand_in) lines.push_back("no passthrough here: the scan stands in for the room");
                    else if (!headset_problems.empty()) lines.push_back(headset_problems.back());
                    hud->setLines(lines);
                    if (const auto* l = hud->layer()) layers.push_back(l);
                }
                if (panel && !passthrough_alone)
                    if (const auto* l = panel->layer()) layers.push_back(l);
            }
            const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - render_start).count();
            XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
            end.displayTime = frame.predictedDisplayTime;
            end.environmentBlendMode = blend;
            end.layerCount = static_cast<uint32_t>(layers.size());
            end.layers = layers.data();
            const XrResult ended = xrEndFrame(session, &end);
            if (ended == XR_ERROR_SESSION_LOST) continue;
            check(instance, ended, "xrEndFrame");
            ++result.frames;
            if (now - last_pose_log >= std::chrono::milliseconds(100)) {
                last_pose_log = now;
                log.write({{"kind", "pose"},
                           {"frame", result.frames - 1},
                           {"display_time_ns", frame.predictedDisplayTime},
                           {"eyes", {poseJson(isometry(views[0].pose)), poseJson(isometry(views[1].pose))}},
                           {"fov", {{views[0].fov.angleLeft, views[0].fov.angleRight, views[0].fov.angleDown, views[0].fov.angleUp},
                                    {views[1].fov.angleLeft, views[1].fov.angleRight, views[1].fov.angleDown, views[1].fov.angleUp}}},
                           {"left_hand", input.hand_tracked ? poseJson(input.hand_in_stage) : nlohmann::json(nullptr)},
                           {"slider", {{"mode", sliderModeName(slider.mode)}, {"inverted", slider.inverted}, {"radius_m", slider.radius_m},
                                       {"opacity", slider.opacity}, {"pose", poseJson(slider.pose)}}},
                           {"reconstruction", current},
                           {"content_frame", poseJson(content_frame)},  // STAGE, or the anchor's pose in STAGE
                           {"render_ms", render_ms},  // CPU time to draw both eyes (GL submission; finished at release)
                           {"sort_ms", renderer->lastFrame().sort_ms},
                           {"splats_drawn", renderer->lastFrame().splats_drawn},
                           {"frame_interval_ms", dt * 1000.0}});
            }
        }
        result.created_anchor = anchor.created();
        result.ok = result.ended == "the user left";
    } catch (const std::exception& e) {
        result.ended = e.what();
    }
    destroyEyeTarget(target);
    renderer.reset();
    if (instance) xrDestroyInstance(instance);  // and the session, spaces and swapchains with it
    platform.reset();
    log.write({{"kind", "end"}, {"reason", result.ended}, {"frames", result.frames}});
    if (options.study) {
        try {
            options.study->end(result.ended);
        } catch (const std::exception&) {
            // the answers are stored already; only the session's end time is missing
        }
    }
    studio.reset();  // after the end line went out
    return result;
}

}  // namespace mrc::xr
