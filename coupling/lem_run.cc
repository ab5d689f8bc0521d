#include "coupling/lem_run.h"
#include "core/required_tables.h"

namespace slopelab::coupling {

void require_lem_table(const core::Case& study_case) {
  if (!study_case.lem)
    throw core::missing_table(study_case.path, "lem", "`slopelab lem`", "a [lem] table with a [lem.search]");
}

lem::LemAnalysisResult run_lem(const core::Case& study_case, const core::PorePressureField& water) {
  require_lem_table(study_case);
  try {
    return lem::run_lem_analysis(study_case, water);
  } catch (const lem::NoAdmissibleCircle& error) {
    throw core::CaseError({error.what()});
  }
}

}  // namespace slopelab::coupling
