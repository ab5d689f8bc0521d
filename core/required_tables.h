#pragma once
// The error of a table a command needs and its case lacks, in one wording
// for every command. A missing table has no line of its own, so the error
// is placed at the file's start:
//   FILE:1:1: TABLE: missing required table for NEEDED_BY (expected EXPECTED)
// (without " for NEEDED_BY" when needed_by is empty).
#include <string>

#include "core/case.h"

namespace slopelab::core {

std::string missing_table_message(const std::string& path, const std::string& table, const std::string& needed_by,
                                  const std::string& expected);

inline CaseError missing_table(const std::string& path, const std::string& table, const std::string& needed_by,
                               const std::string& expected) {
  return CaseError({missing_table_message(path, table, needed_by, expected)});
}

// The case's [sph] table, or the missing-table error naming what needs it.
const SphSettings& required_sph(const Case& study_case, const std::string& needed_by);

}  // namespace slopelab::core
