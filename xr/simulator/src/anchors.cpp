#include "anchors.h"

#include "api_common.h"
#include "entry_points.h"

#include "mrc/util/atomic_file.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

namespace mrc::xrsim {

namespace {

Eigen::Isometry3d yawAbout(const Eigen::Isometry3d& pose, double yaw_deg) {
    Eigen::Isometry3d turned = pose;
    turned.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) * pose.rotation();
    return turned;
}

XrResult newRequest(Instance& inst, XrAsyncRequestIdFB* id) {
    if (!id) return XR_ERROR_VALIDATION_FAILURE;
    *id = inst.next_request++;
    return XR_SUCCESS;
}

template <class Event>
void push(Instance& inst, const Event& event) {
    XrEventDataBuffer buffer{};
    static_assert(sizeof(Event) <= sizeof(XrEventDataBuffer));
    std::memcpy(&buffer, &event, sizeof(Event));
    pushEvent(inst, buffer);
}

// A space of this session for an anchor UUID: the one already made, or a new one.
Space* anchorSpace(Session& s, const std::string& uuid, const Eigen::Isometry3d& pose_in_stage) {
    for (Object* o : runtime().registry.children(s.handle, Kind::Space)) {
        auto* sp = static_cast<Space*>(o);
        if (sp->type == Space::Type::Anchor && sp->uuid == uuid) return sp;
    }
    auto object = std::make_unique<Space>();
    object->session = &s;
    object->type = Space::Type::Anchor;
    object->uuid = uuid;
    object->pose_in_space = toPosef(pose_in_stage);
    Space* raw = object.get();
    runtime().registry.add(std::move(object), s.handle);
    return raw;
}

XrResult anchorOf(XrSpace handle, Space*& out) {
    out = runtime().registry.get<Space>(id(handle), Kind::Space);
    if (!out) return XR_ERROR_HANDLE_INVALID;
    if (!out->session->instance->enabled(XR_FB_SPATIAL_ENTITY_EXTENSION_NAME)) return XR_ERROR_FUNCTION_UNSUPPORTED;
    return XR_SUCCESS;
}

}  // namespace

std::string uuidText(const XrUuidEXT& u) {
    char s[37];
    std::snprintf(s, sizeof s, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", u.data[0], u.data[1], u.data[2],
                  u.data[3], u.data[4], u.data[5], u.data[6], u.data[7], u.data[8], u.data[9], u.data[10], u.data[11], u.data[12],
                  u.data[13], u.data[14], u.data[15]);
    return s;
}

XrUuidEXT uuidFromText(const std::string& text) {
    XrUuidEXT u{};
    int k = 0;
    for (std::size_t i = 0; i + 1 < text.size() && k < 16; ++i) {
        if (text[i] == '-') continue;
        u.data[k++] = static_cast<uint8_t>(std::stoi(text.substr(i, 2), nullptr, 16));
        ++i;
    }
    return u;
}

XrUuidEXT newUuid() {
    static std::mt19937_64 random{std::random_device{}()};
    XrUuidEXT u{};
    for (int i = 0; i < 16; i += 8) {
        const std::uint64_t r = random();
        std::memcpy(&u.data[i], &r, 8);
    }
    u.data[6] = static_cast<uint8_t>((u.data[6] & 0x0f) | 0x40);  // version 4
    u.data[8] = static_cast<uint8_t>((u.data[8] & 0x3f) | 0x80);  // RFC 4122 variant
    return u;
}

std::map<std::string, Eigen::Isometry3d> AnchorStore::load() const {
    std::map<std::string, Eigen::Isometry3d> anchors;
    std::ifstream in(path_);
    if (!in) return anchors;  // nothing saved yet
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object() || !j.contains("anchors") || !j["anchors"].is_array())
        throw std::runtime_error(path_.string() + ": not a simulator anchor store (expected {\"anchors\": [...]})");
    for (const auto& a : j["anchors"]) {
        if (!a.is_object() || !a.contains("uuid") || !a.contains("position") || !a.contains("orientation") ||
            !a["position"].is_array() || a["position"].size() != 3 || !a["orientation"].is_array() || a["orientation"].size() != 4)
            throw std::runtime_error(path_.string() + ": an anchor without uuid, position [x,y,z] and orientation [x,y,z,w]");
        XrPosef p;
        p.position = {a["position"][0].get<float>(), a["position"][1].get<float>(), a["position"][2].get<float>()};
        p.orientation = {a["orientation"][0].get<float>(), a["orientation"][1].get<float>(), a["orientation"][2].get<float>(),
                         a["orientation"][3].get<float>()};
        if (!validPose(p)) throw std::runtime_error(path_.string() + ": anchor " + a["uuid"].get<std::string>() + " has an invalid pose");
        anchors[a["uuid"].get<std::string>()] = toIsometry(p);
    }
    return anchors;
}

void AnchorStore::write(const std::map<std::string, Eigen::Isometry3d>& anchors) const {
    nlohmann::json j = {{"format", "mrcompare-simulator-anchors"}, {"frame", "STAGE: metres, +y up"}, {"anchors", nlohmann::json::array()}};
    for (const auto& [uuid, pose] : anchors) {
        const XrPosef p = toPosef(pose);
        j["anchors"].push_back({{"uuid", uuid},
                                {"position", {p.position.x, p.position.y, p.position.z}},
                                {"orientation", {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}}});
    }
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    writeFileAtomically(path_.string(), [&](std::ostream& out) { out << j.dump(2) << "\n"; });
    std::filesystem::permissions(path_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);  // the user's alone
}

void AnchorStore::put(const std::string& uuid, const Eigen::Isometry3d& pose) {
    auto anchors = load();
    anchors[uuid] = pose;
    write(anchors);
}

bool AnchorStore::erase(const std::string& uuid) {
    auto anchors = load();
    if (!anchors.erase(uuid)) return false;
    write(anchors);
    return true;
}

int AnchorStore::move(const std::string& uuid, const Eigen::Vector3d& translation_m, double yaw_deg) {
    auto anchors = load();
    int moved = 0;
    for (auto& [u, pose] : anchors) {
        if (uuid != "*" && u != uuid) continue;
        pose = yawAbout(pose, yaw_deg);
        pose.translation() += translation_m;
        ++moved;
    }
    if (moved) write(anchors);
    return moved;
}

void runPendingRequests(Instance& instance) {
    auto pending = std::move(instance.pending);
    instance.pending.clear();
    for (auto& request : pending) request();
}

void moveAnchors(Session& s, const std::string& uuid, const Eigen::Vector3d& translation_m, double yaw_deg) {
    try {
        AnchorStore(s.instance->settings.anchor_store).move(uuid, translation_m, yaw_deg);
    } catch (const std::exception& e) {
        logError(std::string("move_anchor: ") + e.what());
    }
    for (Object* o : runtime().registry.children(s.handle, Kind::Space)) {
        auto* sp = static_cast<Space*>(o);
        if (sp->type != Space::Type::Anchor || (uuid != "*" && sp->uuid != uuid)) continue;
        Eigen::Isometry3d pose = yawAbout(toIsometry(sp->pose_in_space), yaw_deg);
        pose.translation() += translation_m;
        sp->pose_in_space = toPosef(pose);
    }
}

namespace api {

XrResult xrCreateSpatialAnchorFB(XrSession session, const XrSpatialAnchorCreateInfoFB* info, XrAsyncRequestIdFB* request) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SPATIAL_ANCHOR_CREATE_INFO_FB);
    Space* base = runtime().registry.get<Space>(id(info->space), Kind::Space);
    if (!base || base->session != s) return XR_ERROR_HANDLE_INVALID;
    if (!validPose(info->poseInSpace)) return XR_ERROR_POSE_INVALID;
    if (info->time <= 0) return XR_ERROR_TIME_INVALID;
    if (XrResult r = newRequest(*s->instance, request); XR_FAILED(r)) return r;
    Eigen::Isometry3d base_pose;
    const bool tracked = spaceInStage(*base, base_pose);
    const Eigen::Isometry3d pose = base_pose * toIsometry(info->poseInSpace);
    const XrAsyncRequestIdFB rid = *request;
    const std::uint64_t session_handle = s->handle;
    s->instance->pending.push_back([rid, session_handle, pose, tracked] {
        Session* s = runtime().registry.get<Session>(session_handle, Kind::Session);
        if (!s) return;
        XrEventDataSpatialAnchorCreateCompleteFB e{XR_TYPE_EVENT_DATA_SPATIAL_ANCHOR_CREATE_COMPLETE_FB};
        e.requestId = rid;
        if (!tracked) {
            e.result = XR_ERROR_POSE_INVALID;  // an anchor on an untracked space has no place
        } else {
            const XrUuidEXT uuid = newUuid();
            Space* sp = anchorSpace(*s, uuidText(uuid), pose);
            e.result = XR_SUCCESS;
            e.space = handleOf<XrSpace>(sp->handle);
            e.uuid = uuid;
        }
        push(*s->instance, e);
    });
    return XR_SUCCESS;
}

XrResult xrGetSpaceUuidFB(XrSpace space, XrUuidEXT* uuid) {
    MRC_XR_LOCK;
    Space* sp = nullptr;
    if (XrResult r = anchorOf(space, sp); XR_FAILED(r)) return r;
    if (!uuid) return XR_ERROR_VALIDATION_FAILURE;
    if (sp->type != Space::Type::Anchor) return XR_ERROR_VALIDATION_FAILURE;  // reference and action spaces have none
    *uuid = uuidFromText(sp->uuid);
    return XR_SUCCESS;
}

XrResult xrEnumerateSpaceSupportedComponentsFB(XrSpace space, uint32_t capacity, uint32_t* count, XrSpaceComponentTypeFB* types) {
    MRC_XR_LOCK;
    Space* sp = nullptr;
    if (XrResult r = anchorOf(space, sp); XR_FAILED(r)) return r;
    std::vector<XrSpaceComponentTypeFB> list;
    if (sp->type == Space::Type::Anchor) {
        list.push_back(XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB);
        if (sp->session->instance->enabled(XR_FB_SPATIAL_ENTITY_STORAGE_EXTENSION_NAME)) list.push_back(XR_SPACE_COMPONENT_TYPE_STORABLE_FB);
    }
    return fillArray(capacity, count, types, list);
}

XrResult xrGetSpaceComponentStatusFB(XrSpace space, XrSpaceComponentTypeFB type, XrSpaceComponentStatusFB* status) {
    MRC_XR_LOCK;
    Space* sp = nullptr;
    if (XrResult r = anchorOf(space, sp); XR_FAILED(r)) return r;
    MRC_XR_CHECK_TYPE(status, XR_TYPE_SPACE_COMPONENT_STATUS_FB);
    if (sp->type != Space::Type::Anchor || (type != XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB && type != XR_SPACE_COMPONENT_TYPE_STORABLE_FB))
        return XR_ERROR_SPACE_COMPONENT_NOT_SUPPORTED_FB;
    status->enabled = (type == XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB ? sp->locatable : sp->storable) ? XR_TRUE : XR_FALSE;
    status->changePending = sp->status_pending ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
}

XrResult xrSetSpaceComponentStatusFB(XrSpace space, const XrSpaceComponentStatusSetInfoFB* info, XrAsyncRequestIdFB* request) {
    MRC_XR_LOCK;
    Space* sp = nullptr;
    if (XrResult r = anchorOf(space, sp); XR_FAILED(r)) return r;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SPACE_COMPONENT_STATUS_SET_INFO_FB);
    const auto type = info->componentType;
    if (sp->type != Space::Type::Anchor || (type != XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB && type != XR_SPACE_COMPONENT_TYPE_STORABLE_FB))
        return XR_ERROR_SPACE_COMPONENT_NOT_SUPPORTED_FB;
    if (sp->status_pending) return XR_ERROR_SPACE_COMPONENT_STATUS_PENDING_FB;
    const bool current = type == XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB ? sp->locatable : sp->storable;
    if (current == static_cast<bool>(info->enabled)) return XR_ERROR_SPACE_COMPONENT_STATUS_ALREADY_SET_FB;
    if (XrResult r = newRequest(*sp->session->instance, request); XR_FAILED(r)) return r;
    sp->status_pending = true;
    const XrAsyncRequestIdFB rid = *request;
    const std::uint64_t handle = sp->handle;
    const bool enabled = info->enabled;
    sp->session->instance->pending.push_back([rid, handle, type, enabled] {
        Space* sp = runtime().registry.get<Space>(handle, Kind::Space);
        if (!sp) return;
        (type == XR_SPACE_COMPONENT_TYPE_LOCATABLE_FB ? sp->locatable : sp->storable) = enabled;
        sp->status_pending = false;
        XrEventDataSpaceSetStatusCompleteFB e{XR_TYPE_EVENT_DATA_SPACE_SET_STATUS_COMPLETE_FB};
        e.requestId = rid;
        e.result = XR_SUCCESS;
        e.space = handleOf<XrSpace>(handle);
        e.uuid = uuidFromText(sp->uuid);
        e.componentType = type;
        e.enabled = enabled ? XR_TRUE : XR_FALSE;
        push(*sp->session->instance, e);
    });
    return XR_SUCCESS;
}

}  // namespace api

namespace {

// Save and erase share everything but the store's call and the event's type: the checks, the
// request, the completion at the next poll, CLOUD refused.
template <class Event>
XrResult storageRequest(XrSession session, XrSpace space, XrSpaceStorageLocationFB location, XrAsyncRequestIdFB* request,
                        XrStructureType event_type, const char* what, void (*apply)(AnchorStore&, const Space&)) {
    MRC_XR_GET(Session, s, session, Kind::Session);
    Space* sp = runtime().registry.get<Space>(id(space), Kind::Space);
    if (!sp || sp->session != s) return XR_ERROR_HANDLE_INVALID;
    if (sp->type != Space::Type::Anchor) return XR_ERROR_SPACE_COMPONENT_NOT_SUPPORTED_FB;
    if (!sp->storable) return XR_ERROR_SPACE_COMPONENT_NOT_ENABLED_FB;
    if (location != XR_SPACE_STORAGE_LOCATION_LOCAL_FB && location != XR_SPACE_STORAGE_LOCATION_CLOUD_FB) return XR_ERROR_VALIDATION_FAILURE;
    if (XrResult r = newRequest(*s->instance, request); XR_FAILED(r)) return r;
    const XrAsyncRequestIdFB rid = *request;
    const std::uint64_t handle = sp->handle;
    s->instance->pending.push_back([rid, handle, location, event_type, what, apply] {
        Space* sp = runtime().registry.get<Space>(handle, Kind::Space);
        if (!sp) return;
        Event e{event_type};
        e.requestId = rid;
        e.space = handleOf<XrSpace>(handle);
        e.uuid = uuidFromText(sp->uuid);
        e.location = location;
        e.result = XR_SUCCESS;
        if (location == XR_SPACE_STORAGE_LOCATION_CLOUD_FB) {
            e.result = XR_ERROR_FEATURE_UNSUPPORTED;  // a simulator has no cloud
        } else {
            try {
                AnchorStore store(sp->session->instance->settings.anchor_store);
                apply(store, *sp);
            } catch (const std::exception& error) {
                logError(std::string(what) + ": " + error.what());
                e.result = XR_ERROR_RUNTIME_FAILURE;
            }
        }
        push(*sp->session->instance, e);
    });
    return XR_SUCCESS;
}

}  // namespace

namespace api {

XrResult xrSaveSpaceFB(XrSession session, const XrSpaceSaveInfoFB* info, XrAsyncRequestIdFB* request) {
    MRC_XR_LOCK;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SPACE_SAVE_INFO_FB);
    if (info->persistenceMode != XR_SPACE_PERSISTENCE_MODE_INDEFINITE_FB) return XR_ERROR_VALIDATION_FAILURE;
    return storageRequest<XrEventDataSpaceSaveCompleteFB>(session, info->space, info->location, request,
                                                          XR_TYPE_EVENT_DATA_SPACE_SAVE_COMPLETE_FB, "saving an anchor",
                                                          [](AnchorStore& store, const Space& sp) { store.put(sp.uuid, toIsometry(sp.pose_in_space)); });
}

XrResult xrEraseSpaceFB(XrSession session, const XrSpaceEraseInfoFB* info, XrAsyncRequestIdFB* request) {
    MRC_XR_LOCK;
    MRC_XR_CHECK_TYPE(info, XR_TYPE_SPACE_ERASE_INFO_FB);
    return storageRequest<XrEventDataSpaceEraseCompleteFB>(session, info->space, info->location, request,
                                                           XR_TYPE_EVENT_DATA_SPACE_ERASE_COMPLETE_FB, "erasing an anchor",
                                                           [](AnchorStore& store, const Space& sp) { store.erase(sp.uuid); });
}

XrResult xrQuerySpacesFB(XrSession session, const XrSpaceQueryInfoBaseHeaderFB* base, XrAsyncRequestIdFB* request) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(base, XR_TYPE_SPACE_QUERY_INFO_FB);
    const auto* info = reinterpret_cast<const XrSpaceQueryInfoFB*>(base);
    if (info->queryAction != XR_SPACE_QUERY_ACTION_LOAD_FB) return XR_ERROR_VALIDATION_FAILURE;
    // The filter: UUIDs, or everything in a storage location (local is all a simulator has).
    std::vector<std::string> wanted;
    bool by_uuid = false;
    XrSpaceStorageLocationFB location = XR_SPACE_STORAGE_LOCATION_LOCAL_FB;
    for (const XrSpaceFilterInfoBaseHeaderFB* f = info->filter; f; f = static_cast<const XrSpaceFilterInfoBaseHeaderFB*>(f->next)) {
        if (f->type == XR_TYPE_SPACE_UUID_FILTER_INFO_FB) {
            const auto* u = reinterpret_cast<const XrSpaceUuidFilterInfoFB*>(f);
            if (u->uuidCount > 0 && !u->uuids) return XR_ERROR_VALIDATION_FAILURE;
            by_uuid = true;
            for (uint32_t i = 0; i < u->uuidCount; ++i) wanted.push_back(uuidText(u->uuids[i]));
        } else if (f->type == XR_TYPE_SPACE_STORAGE_LOCATION_FILTER_INFO_FB) {
            location = reinterpret_cast<const XrSpaceStorageLocationFilterInfoFB*>(f)->location;
        } else if (f->type != XR_TYPE_SPACE_COMPONENT_FILTER_INFO_FB) {
            return XR_ERROR_VALIDATION_FAILURE;
        }
    }
    if (XrResult r = newRequest(*s->instance, request); XR_FAILED(r)) return r;
    const XrAsyncRequestIdFB rid = *request;
    const std::uint64_t session_handle = s->handle;
    const uint32_t max_results = info->maxResultCount;
    s->instance->pending.push_back([=] {
        Session* s = runtime().registry.get<Session>(session_handle, Kind::Session);
        if (!s) return;
        XrEventDataSpaceQueryCompleteFB done{XR_TYPE_EVENT_DATA_SPACE_QUERY_COMPLETE_FB};
        done.requestId = rid;
        done.result = XR_SUCCESS;
        std::vector<XrSpaceQueryResultFB> results;
        try {
            if (location == XR_SPACE_STORAGE_LOCATION_LOCAL_FB) {
                for (const auto& [uuid, pose] : AnchorStore(s->instance->settings.anchor_store).load()) {
                    if (by_uuid && std::find(wanted.begin(), wanted.end(), uuid) == wanted.end()) continue;
                    if (max_results && results.size() >= max_results) break;
                    Space* sp = anchorSpace(*s, uuid, pose);
                    results.push_back({handleOf<XrSpace>(sp->handle), uuidFromText(uuid)});
                }
            }
        } catch (const std::exception& error) {
            logError(std::string("querying anchors: ") + error.what());
            done.result = XR_ERROR_RUNTIME_FAILURE;
        }
        if (!results.empty()) {
            s->instance->query_results[rid] = results;
            XrEventDataSpaceQueryResultsAvailableFB available{XR_TYPE_EVENT_DATA_SPACE_QUERY_RESULTS_AVAILABLE_FB};
            available.requestId = rid;
            push(*s->instance, available);
        }
        push(*s->instance, done);
    });
    return XR_SUCCESS;
}

XrResult xrRetrieveSpaceQueryResultsFB(XrSession session, XrAsyncRequestIdFB request, XrSpaceQueryResultsFB* results) {
    MRC_XR_LOCK;
    MRC_XR_GET(Session, s, session, Kind::Session);
    MRC_XR_CHECK_TYPE(results, XR_TYPE_SPACE_QUERY_RESULTS_FB);
    auto it = s->instance->query_results.find(request);
    if (it == s->instance->query_results.end()) return XR_ERROR_VALIDATION_FAILURE;  // no results for that request (yet)
    const XrResult r = fillArray(results->resultCapacityInput, &results->resultCountOutput, results->results, it->second);
    if (r == XR_SUCCESS && results->resultCapacityInput > 0) s->instance->query_results.erase(it);  // retrieved once
    return r;
}

}  // namespace api
}  // namespace mrc::xrsim
