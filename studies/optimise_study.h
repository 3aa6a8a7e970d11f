#ifndef FLAPFARM_STUDIES_OPTIMISE_STUDY_H_
#define FLAPFARM_STUDIES_OPTIMISE_STUDY_H_

#include "base/progress.h"
#include "studies/report.h"
#include "studies/study_config.h"

namespace flapfarm::studies {

// The `optimise` study: BEM of the pair at a handful of separations -> surrogate over d (its
// error against direct BEM at held-out separations reported) -> the design problem (separation,
// heading, PTO) with exact gradients (checked against finite differences) -> a global pass
// (NLopt) and local solves (Ipopt) for the default weighting -> epsilon-constraint fronts of AEP
// against platform mass and mooring load, with a weighted-sum front for comparison. Every
// solver's termination is in the report.
Report OptimiseReport(const StudyConfig& config, const ProgressCallback& progress);

// The same study on the moored floating system (platform.kind = "floating";
// studies/optimise_floating_study.cc); OptimiseReport dispatches to it.
Report FloatingOptimiseReport(const StudyConfig& config, const ProgressCallback& progress);

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_OPTIMISE_STUDY_H_
