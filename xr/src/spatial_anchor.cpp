#include "spatial_anchor.h"

#include "session_log.h"

#include <iostream>

namespace mrc::xr {

SpatialAnchor::SpatialAnchor(XrInstance instance, XrSession session, XrSpace stage, bool offered, SessionLog& log, Problem problem)
    : instance_(instance), session_(session), stage_(stage), offered_(offered), log_(log), problem_(std::move(problem)) {}

void SpatialAnchor::find(const std::string& uuid) {
    uuid_ = uuid;
    if (!uuidFromText(uuid, wanted_)) {
        problem_("the transform's anchor UUID '" + uuid + "' is malformed: the reconstructions are shown in STAGE");
        return;
    }
    if (!offered_) {
        problem_("this runtime has no spatial anchors: the transform's anchor " + uuid + " cannot be found; the reconstructions are shown in STAGE");
        return;
    }
    XrSpaceUuidFilterInfoFB filter{XR_TYPE_SPACE_UUID_FILTER_INFO_FB};
    filter.uuidCount = 1;
    filter.uuids = &wanted_;
    XrSpaceQueryInfoFB query{XR_TYPE_SPACE_QUERY_INFO_FB};
    query.queryAction = XR_SPACE_QUERY_ACTION_LOAD_FB;
    query.maxResultCount = 1;
    query.filter = reinterpret_cast<const XrSpaceFilterInfoBaseHeaderFB*>(&filter);
    check(instance_, function<PFN_xrQuerySpacesFB>(instance_, "xrQuerySpacesFB")(
                         session_, reinterpret_cast<const XrSpaceQueryInfoBaseHeaderFB*>(&query), &query_),
          "xrQuerySpacesFB");
    log_.write({{"kind", "anchor"}, {"state", "looking"}, {"uuid", uuid}});
}

void SpatialAnchor::createAtOrigin(XrTime time) {
    if (create_asked_) return;
    create_asked_ = true;
    if (!offered_) {
        problem_("this runtime has no spatial anchors: none was created");
        return;
    }
    XrSpatialAnchorCreateInfoFB create{XR_TYPE_SPATIAL_ANCHOR_CREATE_INFO_FB};
    create.space = stage_;  // the scan's origin
    create.poseInSpace.orientation.w = 1.f;
    create.time = time;
    check(instance_, function<PFN_xrCreateSpatialAnchorFB>(instance_, "xrCreateSpatialAnchorFB")(session_, &create, &create_),
          "xrCreateSpatialAnchorFB");
}

void SpatialAnchor::handleEvent(const XrEventDataBuffer& event) {
    if (event.type == XR_TYPE_EVENT_DATA_SPACE_QUERY_RESULTS_AVAILABLE_FB &&
        reinterpret_cast<const XrEventDataSpaceQueryResultsAvailableFB*>(&event)->requestId == query_) {
        auto retrieve = function<PFN_xrRetrieveSpaceQueryResultsFB>(instance_, "xrRetrieveSpaceQueryResultsFB");
        XrSpaceQueryResultFB result{};
        XrSpaceQueryResultsFB results{XR_TYPE_SPACE_QUERY_RESULTS_FB};
        results.resultCapacityInput = 1;
        results.results = &result;
        if (XR_SUCCEEDED(retrieve(session_, query_, &results)) && results.resultCountOutput > 0) {
            space_ = result.space;
            log_.write({{"kind", "anchor"}, {"state", "found"}, {"uuid", uuid_}});
        }
    } else if (event.type == XR_TYPE_EVENT_DATA_SPACE_QUERY_COMPLETE_FB &&
               reinterpret_cast<const XrEventDataSpaceQueryCompleteFB*>(&event)->requestId == query_) {
        if (!space_) problem_("the spatial anchor " + uuid_ + " was not found in this headset: the reconstructions are shown in STAGE");
    } else if (event.type == XR_TYPE_EVENT_DATA_SPATIAL_ANCHOR_CREATE_COMPLETE_FB) {
        const auto* e = reinterpret_cast<const XrEventDataSpatialAnchorCreateCompleteFB*>(&event);
        if (e->requestId != create_) return;
        if (XR_FAILED(e->result)) {
            problem_("the spatial anchor could not be made: " + resultName(instance_, e->result));
            return;
        }
        XrSpaceSaveInfoFB save{XR_TYPE_SPACE_SAVE_INFO_FB};
        save.space = e->space;
        save.location = XR_SPACE_STORAGE_LOCATION_LOCAL_FB;
        save.persistenceMode = XR_SPACE_PERSISTENCE_MODE_INDEFINITE_FB;
        check(instance_, function<PFN_xrSaveSpaceFB>(instance_, "xrSaveSpaceFB")(session_, &save, &save_), "xrSaveSpaceFB");
    } else if (event.type == XR_TYPE_EVENT_DATA_SPACE_SAVE_COMPLETE_FB) {
        const auto* e = reinterpret_cast<const XrEventDataSpaceSaveCompleteFB*>(&event);
        if (e->requestId != save_) return;
        if (XR_FAILED(e->result)) {
            problem_("the spatial anchor could not be saved: " + resultName(instance_, e->result));
            return;
        }
        created_ = uuidText(e->uuid);
        std::cout << "Saved spatial anchor " << created_ << " at the scan's origin: export the registration anchored to it to find the room again.\n"
                  << std::flush;
        log_.write({{"kind", "anchor"}, {"state", "saved"}, {"uuid", created_}});
    }
}

std::optional<Eigen::Isometry3d> SpatialAnchor::locate(XrTime time) const {
    if (!space_) return std::nullopt;
    XrSpaceLocation where{XR_TYPE_SPACE_LOCATION};
    if (XR_FAILED(xrLocateSpace(space_, stage_, time, &where))) return std::nullopt;
    const XrSpaceLocationFlags needed = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
    if ((where.locationFlags & needed) != needed) return std::nullopt;
    return isometry(where.pose);
}

}  // namespace mrc::xr
