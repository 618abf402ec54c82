#pragma once

/// A point-list CSV named on deltactl's command line (replay FILE.csv, --points FILE.csv).

#include <iosfwd>
#include <optional>
#include <string>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>

namespace deltalab::cli {

/// The list in `path`, read and checked with `kinematics`; nullopt after writing
/// "FILE:LINE: reason" to `err`. Rows of only empty cells are skipped with a line
/// "FILE: skipped N empty rows" on `out`.
std::optional<core::PointList> readPointFile(const std::string& path,
                                             const core::DeltaKinematics& kinematics,
                                             std::ostream& out, std::ostream& err);

} // namespace deltalab::cli
