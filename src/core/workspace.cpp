#include <algorithm>
#include <cmath>
#include <cstdio>

#include <deltalab/core/workspace.h>

namespace deltalab::core {

namespace {

/// Bounds of FK over a joint grid that includes the limits: tight, since the workspace's
/// extremes lie on joint-limit faces or on the forearm-stretched boundary that the grid brackets.
Eigen::AlignedBox3d jointGridBounds(const DeltaKinematics& kin, int steps) {
    const DeltaGeometry& g = kin.geometry();
    const int n = std::max(steps, 1) + 1;
    std::vector<JointAngles> angles;
    angles.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
                   static_cast<std::size_t>(n));
    auto at = [&](std::size_t joint, int i) {
        const JointLimits& l = g.limits[joint];
        return l.minDeg + (l.maxDeg - l.minDeg) * i / (n - 1);
    };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            for (int k = 0; k < n; ++k) {
                angles.emplace_back(at(0, i), at(1, j), at(2, k));
            }
        }
    }
    std::vector<FkResult> results(angles.size());
    kin.forward(angles.data(), results.data(), angles.size());
    Eigen::AlignedBox3d box;
    for (const FkResult& r : results) {
        if (r.ok()) {
            box.extend(r.position);
        }
    }
    return box;
}

/// Number of cells of `cellMm` covering [lo, hi] with a margin of two cells each side; a double,
/// since huge dimensions may need more than any integer holds.
double cellsCovering(double lo, double hi, double cellMm) {
    return std::ceil((hi - lo) / cellMm) + 4.0;
}

/// Cells of the volume grid of edge `cellMm` around `box`.
double gridCells(const Eigen::AlignedBox3d& box, double cellMm) {
    return cellsCovering(box.min().x(), box.max().x(), cellMm) *
           cellsCovering(box.min().y(), box.max().y(), cellMm) *
           cellsCovering(box.min().z(), box.max().z(), cellMm);
}

/// The finest cell edge, a multiple of 0.1 mm, whose grid around `box` fits
/// kMaxWorkspaceCells; 0 when none does. The count only falls as the cell grows, so: double
/// until one fits, then bisect between the last that did not and the first that did.
double finestCellWithinLimit(const Eigen::AlignedBox3d& box, double cellMm) {
    const auto fits = [&](double tenths) {
        return gridCells(box, tenths / 10.0) <= static_cast<double>(kMaxWorkspaceCells);
    };
    double tooFine = std::floor(cellMm * 10.0); // in tenths of a mm
    double fitting = std::max(tooFine, 1.0) * 2.0;
    for (int i = 0; !fits(fitting); ++i) {
        if (i == 2000 || !std::isfinite(fitting)) {
            return 0.0;
        }
        tooFine = fitting;
        fitting *= 2.0;
    }
    while (fitting - tooFine > 1.0) {
        const double middle = std::floor((tooFine + fitting) / 2.0);
        (fits(middle) ? fitting : tooFine) = middle;
    }
    return fitting / 10.0;
}

} // namespace

std::string WorkspaceSample::describe() const {
    char buffer[200];
    switch (status) {
    case WorkspaceStatus::Ok: return {};
    case WorkspaceStatus::InvalidGeometry:
        return "the dimensions make no robot (or the cell is not > 0 mm)";
    case WorkspaceStatus::NothingReachable:
        std::snprintf(buffer, sizeof buffer, "no reachable cell at %.3f mm", cellMm);
        return buffer;
    case WorkspaceStatus::TooManyCells:
        std::snprintf(buffer, sizeof buffer,
                      "the workspace needs %.3g cells of %.3f mm, more than the limit of %llu",
                      static_cast<double>(cellsNeeded), cellMm,
                      static_cast<unsigned long long>(kMaxWorkspaceCells));
        std::string text = buffer;
        if (suggestedCellMm > 0.0) {
            std::snprintf(buffer, sizeof buffer, "; cells of %.1f mm or more fit", suggestedCellMm);
            text += buffer;
        }
        return text;
    }
    return {};
}

WorkspaceSample sampleWorkspace(const DeltaKinematics& kin, const WorkspaceOptions& options) {
    WorkspaceSample out;
    out.cellMm = options.cellMm;
    if (!kin.valid() || !(options.cellMm > 0.0)) {
        return out;
    }
    const Eigen::AlignedBox3d box = jointGridBounds(kin, options.jointSteps);
    if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite()) {
        out.status = WorkspaceStatus::NothingReachable;
        return out;
    }
    out.zMinMm = box.min().z();
    out.zMaxMm = box.max().z();

    const double c = options.cellMm;
    const double cells = gridCells(box, c);
    if (!(cells <= static_cast<double>(kMaxWorkspaceCells))) {
        out.status = WorkspaceStatus::TooManyCells;
        out.cellsNeeded =
            std::isfinite(cells) && cells < 1.8e19 ? static_cast<std::uint64_t>(cells) : UINT64_MAX;
        out.suggestedCellMm = finestCellWithinLimit(box, c);
        return out;
    }
    // Within the limit every count fits an int.
    const int nx = static_cast<int>(cellsCovering(box.min().x(), box.max().x(), c));
    const int ny = static_cast<int>(cellsCovering(box.min().y(), box.max().y(), c));
    const int nz = static_cast<int>(cellsCovering(box.min().z(), box.max().z(), c));
    const Eigen::Vector3d origin = box.min() - Eigen::Vector3d::Constant(1.5 * c);

    // Fixed-size batches keep the memory small whatever the grid, while still batching IK.
    constexpr std::size_t kBatch = 4096;
    std::vector<Position> batch(kBatch);
    std::vector<IkResult> results(kBatch);
    std::size_t n = 0;
    const auto flush = [&] {
        kin.inverse(batch.data(), results.data(), n);
        for (std::size_t m = 0; m < n; ++m) {
            if (results[m].ok()) {
                ++out.reachableCells;
                out.bounds.extend(batch[m]);
            }
        }
        out.testedCells += n;
        n = 0;
    };
    for (int k = 0; k < nz; ++k) {
        const double z = origin.z() + k * c;
        if (z >= 0.0) {
            continue;
        }
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                batch[n++] = Position(origin.x() + i * c, origin.y() + j * c, z);
                if (n == kBatch) {
                    flush();
                }
            }
        }
    }
    flush();
    out.volumeMm3 = static_cast<double>(out.reachableCells) * c * c * c;
    out.ok = out.reachableCells > 0;
    out.status = out.ok ? WorkspaceStatus::Ok : WorkspaceStatus::NothingReachable;
    return out;
}

WorkspaceSlice sliceWorkspace(const DeltaKinematics& kin, double zMm, double cellMm) {
    WorkspaceSlice s;
    s.zMm = zMm;
    s.cellMm = cellMm;
    if (!kin.valid() || !(cellMm > 0.0) || !std::isfinite(zMm)) {
        return s;
    }
    // No point of the platform can be further from the axis than a fully stretched arm.
    const DeltaGeometry& g = kin.geometry();
    const double reach = (g.f - g.e) / (2.0 * std::sqrt(3.0)) + g.rf + g.re;
    const double columns = 2.0 * std::ceil(reach / cellMm) + 1.0;
    if (!(columns * columns <= static_cast<double>(kMaxWorkspaceCells))) {
        return s;
    }
    s.columns = s.rows = static_cast<int>(columns);
    s.x0Mm = s.y0Mm = -(s.columns / 2) * cellMm;
    std::vector<Position> points;
    points.reserve(static_cast<std::size_t>(s.columns) * static_cast<std::size_t>(s.rows));
    for (int row = 0; row < s.rows; ++row) {
        for (int col = 0; col < s.columns; ++col) {
            points.emplace_back(s.x0Mm + col * cellMm, s.y0Mm + row * cellMm, zMm);
        }
    }
    std::vector<IkResult> results(points.size());
    kin.inverse(points.data(), results.data(), points.size());
    s.reachable.resize(points.size());
    std::size_t count = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
        s.reachable[i] = results[i].ok() ? 1 : 0;
        count += s.reachable[i];
    }
    s.areaMm2 = static_cast<double>(count) * cellMm * cellMm;
    return s;
}

} // namespace deltalab::core
