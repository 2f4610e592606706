// Reference spaces (VIEW, LOCAL, STAGE with 4 x 5 m bounds; LOCAL_FLOOR is XR_EXT_local_floor,
// which the 1.0.20 headers do not know, so it is not offered), action spaces of the controllers'
// grip and aim poses, and xrLocateSpace.
#include "api_common.h"
#include "entry_points.h"

namespace mrc::xrsim {

namespace {

constexpr float kStageWidthM = 4.f, kStageDepthM = 5.f;  // the built-in room's floor

std::vector<XrReferenceSpaceType> referenceSpaces() {
    return {XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL, XR_REFERENCE_SPACE_TYPE_STAGE};
}

bool known(XrReferenceSpaceType t) {
    for (auto r : referenceSpaces())
        if (r == t) return true;
    return false;
}

// Which hand an action space follows, and whether it is the aim pose: from the action's
// suggested bindings for the profile currently bound to that hand.
bool actionPose(const Session& s, const Action& action, XrPath subaction, Eigen::Isometry3d& pose) {
    const Instance& inst = *s.instance;
    for (int hand : {kLeft, kRight}) {
        const std::string user = hand == kLeft ? "/user/hand/left" : "/user/hand/right";
        if (subaction != XR_NULL_PATH) {
            const std::string* sp = inst.paths.find(subaction);
            if (!sp || *sp != user) continue;
        }
        const auto profile = s.current_profile.find(user);
        if (profile == s.current_profile.end()) continue;
        const auto bindings = action.bindings.find(profile->second);
        if (bindings == action.bindings.end()) continue;
        for (const std::string& b : bindings->second) {
            if (b.rfind(user + "/input/", 0) != 0) continue;
            const bool aim = b == user + "/input/aim/pose" || b == user + "/input/aim";
            const bool grip = b == user + "/input/grip/pose" || b == user + "/input/grip";
            if (!aim && !grip) continue;
            const ControllerState& c = s.devices.hands[hand];
            if (!c.tracked) return false;
            pose = (aim ? c.aim() : c.grip).isometry();
            return true;
        }
    }
    return false;
}

}  // namespace

bool spaceInStage(const Space& space, Eigen::Isometry3d& pose) {
    const Session& s = *space.session;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    bool tracked = true;
    if (space.type == Space::Type::Reference) {
        switch (space.reference) {
        case XR_REFERENCE_SPACE_TYPE_VIEW: origin = s.devices.head.isometry(); break;
        case XR_REFERENCE_SPACE_TYPE_LOCAL: origin = s.local_in_stage; break;
        default: break;  // STAGE is the frame poses are kept in
        }
    } else if (space.type == Space::Type::Anchor) {
        return (pose = toIsometry(space.pose_in_space), space.locatable);  // an anchor's pose is kept in STAGE
    } else {
        const Action* action = runtime().registry.get<Action>(space.action, Kind::Action);
        tracked = action && actionPose(s, *action, space.subaction, origin);
    }
    pose = origin * toIsometry(space.pose_in_space);
    return tracked;
}

namespace api {

XrResult xrEnumerateReferenceSpaces(XrSession session, uint32_t capacity, uint32_t* count, XrReferenceSpaceType* spaces) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    (void)s;
    return fillArray(capacity, count, spaces, referenceSpaces());
}

XrResult xrCreateReferenceSpace(XrSession session, const XrReferenceSpaceCreateInfo* info, XrSpace* space) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
    if (!space) return XR_ERROR_VALIDATION_FAILURE;
    if (s->loss_pending) return XR_ERROR_SESSION_LOST;
    if (!known(info->referenceSpaceType)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (!validPose(info->poseInReferenceSpace)) return XR_ERROR_POSE_INVALID;
    auto object = std::make_unique<Space>();
    object->session = s;
    object->type = Space::Type::Reference;
    object->reference = info->referenceSpaceType;
    object->pose_in_space = info->poseInReferenceSpace;
    *space = handleOf<XrSpace>(runtime().registry.add(std::move(object), s->handle));
    return XR_SUCCESS;
}

XrResult xrGetReferenceSpaceBoundsRect(XrSession session, XrReferenceSpaceType type, XrExtent2Df* bounds) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    (void)s;
    if (!bounds) return XR_ERROR_VALIDATION_FAILURE;
    if (!known(type)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
    if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
        *bounds = {0.f, 0.f};
        return XR_SPACE_BOUNDS_UNAVAILABLE;
    }
    *bounds = {kStageWidthM, kStageDepthM};
    return XR_SUCCESS;
}

XrResult xrCreateActionSpace(XrSession session, const XrActionSpaceCreateInfo* info, XrSpace* space) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_ACTION_SPACE_CREATE_INFO);
    if (!space) return XR_ERROR_VALIDATION_FAILURE;
    MRC_XR_GET(Action, action, info->action, Kind::Action);
    if (action->set->instance != s->instance) return XR_ERROR_HANDLE_INVALID;
    if (action->type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
    if (info->subactionPath != XR_NULL_PATH) {
        if (!s->instance->paths.find(info->subactionPath)) return XR_ERROR_PATH_INVALID;
        if (std::find(action->subactions.begin(), action->subactions.end(), info->subactionPath) == action->subactions.end())
            return XR_ERROR_PATH_UNSUPPORTED;
    }
    if (!validPose(info->poseInActionSpace)) return XR_ERROR_POSE_INVALID;
    auto object = std::make_unique<Space>();
    object->session = s;
    object->type = Space::Type::Action;
    object->action = action->handle;
    object->subaction = info->subactionPath;
    object->pose_in_space = info->poseInActionSpace;
    *space = handleOf<XrSpace>(runtime().registry.add(std::move(object), s->handle));
    return XR_SUCCESS;
}

XrResult xrLocateSpace(XrSpace space, XrSpace base, XrTime time, XrSpaceLocation* location) {
    MRC_XR_LOCK;
    MRC_XR_GET(Space, sp, space, Kind::Space);
    MRC_XR_GET(Space, bs, base, Kind::Space);
    MRC_XR_CHECK_TYPE(location, XR_TYPE_SPACE_LOCATION);
    if (sp->session != bs->session) return XR_ERROR_VALIDATION_FAILURE;
    if (time <= 0) return XR_ERROR_TIME_INVALID;
    Eigen::Isometry3d a, b;
    const bool tracked = spaceInStage(*sp, a) & spaceInStage(*bs, b);
    if (auto* v = findInChainOut<XrSpaceVelocity>(location->next, XR_TYPE_SPACE_VELOCITY)) v->velocityFlags = 0;
    if (!tracked) {
        location->locationFlags = 0;
        location->pose = {{0, 0, 0, 1}, {0, 0, 0}};
        return XR_SUCCESS;
    }
    location->pose = toPosef(b.inverse() * a);
    location->locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                              XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
    return XR_SUCCESS;
}

XrResult xrDestroySpace(XrSpace space) {
    MRC_XR_LOCK;
    MRC_XR_GET(Space, sp, space, Kind::Space);
    runtime().registry.destroy(sp->handle);
    return XR_SUCCESS;
}

}  // namespace api
}  // namespace mrc::xrsim
