#ifndef FLAPFARM_STUDIES_ARRAY_LAYOUT_STUDY_H_
#define FLAPFARM_STUDIES_ARRAY_LAYOUT_STUDY_H_

// The array_layout study (issue 14): the flaps of [layout] (fixed dual-flap platforms or sea-bed
// flaps) at a site. The flap's interaction characteristics are computed once per frequency of the
// [aep] grid by flapfarm's BEM (bem_characteristics.h); the layout is solved by the interaction
// model (array_coefficients.h) into the hinge coefficients of the whole array, which the one
// system model turns into each flap's response with its PTO in irregular seas
// (hydro::SolveIrregularPower) over every (Hs, Te) bin of the site's climate: AEP per flap and
// for the array, and q = AEP / (N AEP of the isolated flap, from the same characteristics).

#include "base/progress.h"
#include "studies/report.h"
#include "studies/study_config.h"

namespace flapfarm::studies {

Report ArrayLayoutReport(const StudyConfig& config, const ProgressCallback& progress);

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_ARRAY_LAYOUT_STUDY_H_
