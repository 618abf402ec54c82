#include "point_file.h"

#include <ostream>
#include <utility>

#include <deltalab/core/point_csv.h>

namespace deltalab::cli {

std::optional<core::PointList> readPointFile(const std::string& path,
                                             const core::DeltaKinematics& kinematics,
                                             std::ostream& out, std::ostream& err) {
    core::PointCsvReadResult file = core::PointCsv::read(path, kinematics);
    if (!file.ok) {
        err << file.error.toString() << "\n";
        return std::nullopt;
    }
    if (file.skippedEmptyRows > 0) {
        out << path << ": skipped " << file.skippedEmptyRows << " empty row"
            << (file.skippedEmptyRows == 1 ? "" : "s") << "\n";
    }
    return std::move(file.points);
}

} // namespace deltalab::cli
