#include "core/required_tables.h"

namespace slopelab::core {

std::string missing_table_message(const std::string& path, const std::string& table, const std::string& needed_by,
                                  const std::string& expected) {
  return path + ":1:1: " + table + ": missing required table" + (needed_by.empty() ? "" : " for " + needed_by) +
         " (expected " + expected + ")";
}

const SphSettings& required_sph(const Case& study_case, const std::string& needed_by) {
  if (!study_case.sph) throw missing_table(study_case.path, "sph", needed_by, "an [sph] table with at least dx");
  return *study_case.sph;
}

}  // namespace slopelab::core
