// A realistic synthetic study as a study file (mrcompare study simulate): the paper's design
// (reconstructions compared in several rooms, a Latin square, every questionnaire) answered by
// simulated participants, so the analysis and the report can be seen without a real study.
//
// Each reconstruction has a latent visual quality and a registration quality per room (the
// given effects plus a room-to-room spread). A per-reconstruction item's rating is the model the
// analysis fits (stats/simulate.h): loading × quality + σ b_participant + logistic noise, cut at
// thresholds spread evenly over the item's scale; the misalignment items run the other way. TLX,
// SSQ and UMUX-LITE answers come from per-participant levels with item offsets. The registration
// measures (residual median, share within 2 cm, inlier RMSE, fitness) follow the registration
// quality with noise and are kept in the study's "objective_measures" note; the "simulated" note
// makes every report say so on its first page.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mrc::study {

struct SimulatedStudyRequest {
    std::uint64_t seed = 1;
    int participants = 30;  // the paper's
    std::vector<std::string> conditions = {"splatfacto", "splatfacto-mcmc", "scaniverse", "postshot", "polycam"};
    std::vector<double> visual_quality = {0.0, 0.7, -0.4, 1.1, -1.2};        // latent, per condition
    std::vector<double> registration_quality = {0.4, 0.8, 0.0, 0.5, -0.8};   // latent, per condition
    std::vector<std::string> rooms = {"office", "lab", "lounge"};
    double room_spread = 0.35;        // SD of a condition's quality from room to room
    double participant_sigma = 0.9;   // the random intercept's SD on the latent scale
    std::string design = "latin";
    bool tlx_weights = true;          // also the 15 pairwise comparisons (weighted TLX)
};

// Writes the study to `path`, replacing a study this simulator made there; any other study with
// answers is refused, as StudyDatabase::create refuses it;
// returns how many answers it holds. Throws ParameterError for an impossible request.
std::int64_t writeSimulatedStudy(const std::string& path, const SimulatedStudyRequest& request);

}  // namespace mrc::study
