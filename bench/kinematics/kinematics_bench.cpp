/// Kinematics benchmark: deltalab::core's FK, IK and Jacobian against the classic
/// closed-form formulas (classic_baseline.cpp), on the same inputs in the same run.
///
/// Names are "<op>/<mode>/<impl>[/<points>]" so scripts/bench_ratios.py can pair them:
///   op    fk | ik | jacobian
///   mode  single  one call per iteration, cycling through kSinglePoints inputs
///         batch   the core's batch API over <points> inputs (split over cores when large)
///         loop    a loop calling the single-point function over the same <points> inputs
///   impl  core | baseline
/// Batch and loop runs carry a "points" counter; the script divides by it for ns per point.
///
/// Inputs are drawn once, before anything is timed: motor angles uniform in the default robot's
/// −20…89° limits, kept when the core solves FK and IK of them without a failure; the positions
/// are their FK. Before the first benchmark the core and the baseline are checked to agree on
/// every input, so the comparison is of the same answers.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <deltalab/core/delta_kinematics.h>

#include "classic_baseline.h"

namespace {

using deltalab::core::DeltaKinematics;
using deltalab::core::FkResult;
using deltalab::core::IkResult;
using deltalab::core::JacobianResult;
using deltalab::core::JointAngles;
using deltalab::core::Position;
namespace classic = deltalab::bench::classic;

/// Largest batch; every benchmark reads a prefix of the same inputs.
constexpr std::size_t kMaxPoints = 65536;
/// Single-call benchmarks cycle through this many inputs (a power of two, fits in L1/L2).
constexpr std::size_t kSinglePoints = 1024;
/// Core and baseline must agree to this [mm] and [deg] on every input.
constexpr double kAgreementTolerance = 1e-9;
constexpr unsigned kSeed = 20090101;

struct Inputs {
    std::vector<JointAngles> angles; ///< [deg], inside the limits
    std::vector<Position> positions; ///< [mm], positions[i] = FK(angles[i])
};

/// The baseline's output in the same shape as the core's, for the loop benchmarks.
struct ClassicFk {
    int status;
    double x, y, z; ///< [mm]
};
struct ClassicIk {
    int status;
    double theta1, theta2, theta3; ///< [deg]
};

[[noreturn]] void fail(const char* what, std::size_t index, double difference) {
    std::fprintf(stderr,
                 "deltalab_bench_kinematics: core and baseline disagree on input %zu (%s, "
                 "difference %.3g); the comparison would not be of the same answers\n",
                 index, what, difference);
    std::exit(EXIT_FAILURE);
}

/// Aborts unless the baseline gives the core's answer, within kAgreementTolerance, everywhere.
void checkAgreement(const DeltaKinematics& kin, const Inputs& in) {
    for (std::size_t i = 0; i < in.angles.size(); ++i) {
        const JointAngles& q = in.angles[i];
        const Position& p = in.positions[i];
        double x = 0;
        double y = 0;
        double z = 0;
        if (classic::delta_calcForward(q[0], q[1], q[2], x, y, z) != 0) {
            fail("baseline FK has no solution", i, 0.0);
        }
        const double fkError = (Position(x, y, z) - p).cwiseAbs().maxCoeff();
        if (!(fkError <= kAgreementTolerance)) {
            fail("FK position", i, fkError);
        }
        double t1 = 0;
        double t2 = 0;
        double t3 = 0;
        if (classic::delta_calcInverse(p[0], p[1], p[2], t1, t2, t3) != 0) {
            fail("baseline IK has no solution", i, 0.0);
        }
        const IkResult ik = kin.inverse(p);
        if (!ik.ok()) {
            fail("core IK failed", i, 0.0);
        }
        const double ikError = (JointAngles(t1, t2, t3) - ik.angles).cwiseAbs().maxCoeff();
        if (!(ikError <= kAgreementTolerance)) {
            fail("IK angles", i, ikError);
        }
    }
}

Inputs makeInputs() {
    const DeltaKinematics kin;
    const auto& limits = kin.geometry().limits;
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Inputs in;
    in.angles.reserve(kMaxPoints);
    in.positions.reserve(kMaxPoints);
    while (in.angles.size() < kMaxPoints) {
        JointAngles q;
        for (int j = 0; j < 3; ++j) {
            const auto& l = limits[static_cast<std::size_t>(j)];
            q[j] = l.minDeg + (l.maxDeg - l.minDeg) * unit(rng);
        }
        const FkResult fk = kin.forward(q);
        if (fk.ok() && kin.inverse(fk.position).ok()) {
            in.angles.push_back(q);
            in.positions.push_back(fk.position);
        }
    }
    checkAgreement(kin, in);
    return in;
}

const Inputs& inputs() {
    static const Inputs in = makeInputs();
    return in;
}

// --- single calls -------------------------------------------------------------------------

void fkSingleCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::vector<JointAngles>& in = inputs().angles;
    std::size_t i = 0;
    for (auto _ : state) {
        FkResult r = kin.forward(in[i]);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kSinglePoints;
    }
}

void fkSingleBaseline(benchmark::State& state) {
    const std::vector<JointAngles>& in = inputs().angles;
    std::size_t i = 0;
    for (auto _ : state) {
        const JointAngles& q = in[i];
        ClassicFk r{};
        r.status = classic::delta_calcForward(q[0], q[1], q[2], r.x, r.y, r.z);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kSinglePoints;
    }
}

void ikSingleCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::vector<Position>& in = inputs().positions;
    std::size_t i = 0;
    for (auto _ : state) {
        IkResult r = kin.inverse(in[i]);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kSinglePoints;
    }
}

void ikSingleBaseline(benchmark::State& state) {
    const std::vector<Position>& in = inputs().positions;
    std::size_t i = 0;
    for (auto _ : state) {
        const Position& p = in[i];
        ClassicIk r{};
        r.status = classic::delta_calcInverse(p[0], p[1], p[2], r.theta1, r.theta2, r.theta3);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kSinglePoints;
    }
}

void jacobianSingleCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::vector<JointAngles>& in = inputs().angles;
    std::size_t i = 0;
    for (auto _ : state) {
        JacobianResult r = kin.jacobian(in[i]);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % kSinglePoints;
    }
}

// --- many points --------------------------------------------------------------------------

std::size_t pointsOf(const benchmark::State& state) {
    return static_cast<std::size_t>(state.range(0));
}

void finishPoints(benchmark::State& state, std::size_t n) {
    state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(n));
    state.counters["points"] = static_cast<double>(n);
}

void fkBatchCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::size_t n = pointsOf(state);
    const JointAngles* in = inputs().angles.data();
    std::vector<FkResult> out(n);
    for (auto _ : state) {
        kin.forward(in, out.data(), n);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

void fkLoopCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::size_t n = pointsOf(state);
    const JointAngles* in = inputs().angles.data();
    std::vector<FkResult> out(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = kin.forward(in[i]);
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

void fkLoopBaseline(benchmark::State& state) {
    const std::size_t n = pointsOf(state);
    const JointAngles* in = inputs().angles.data();
    std::vector<ClassicFk> out(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            const JointAngles& q = in[i];
            ClassicFk& r = out[i];
            r.status = classic::delta_calcForward(q[0], q[1], q[2], r.x, r.y, r.z);
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

void ikBatchCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::size_t n = pointsOf(state);
    const Position* in = inputs().positions.data();
    std::vector<IkResult> out(n);
    for (auto _ : state) {
        kin.inverse(in, out.data(), n);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

void ikLoopCore(benchmark::State& state) {
    const DeltaKinematics kin;
    const std::size_t n = pointsOf(state);
    const Position* in = inputs().positions.data();
    std::vector<IkResult> out(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = kin.inverse(in[i]);
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

void ikLoopBaseline(benchmark::State& state) {
    const std::size_t n = pointsOf(state);
    const Position* in = inputs().positions.data();
    std::vector<ClassicIk> out(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            const Position& p = in[i];
            ClassicIk& r = out[i];
            r.status = classic::delta_calcInverse(p[0], p[1], p[2], r.theta1, r.theta2, r.theta3);
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    finishPoints(state, n);
}

/// Batch sizes: one below the core's threading threshold, one well above it.
constexpr std::int64_t kSmallBatch = 1024;
constexpr std::int64_t kLargeBatch = static_cast<std::int64_t>(kMaxPoints);

/// The fastest repetition, next to the median: the run least disturbed by other processes.
double fastest(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}

void registerAll() {
    using Fn = void (*)(benchmark::State&);
    const struct {
        const char* name;
        Fn fn;
    } single[] = {
        {"fk/single/core", fkSingleCore},
        {"fk/single/baseline", fkSingleBaseline},
        {"ik/single/core", ikSingleCore},
        {"ik/single/baseline", ikSingleBaseline},
        {"jacobian/single/core", jacobianSingleCore},
    };
    for (const auto& b : single) {
        benchmark::RegisterBenchmark(b.name, b.fn)
            ->Unit(benchmark::kNanosecond)
            ->ComputeStatistics("min", fastest);
    }
    const struct {
        const char* name;
        Fn fn;
    } many[] = {
        {"fk/batch/core", fkBatchCore},       {"fk/loop/core", fkLoopCore},
        {"fk/loop/baseline", fkLoopBaseline}, {"ik/batch/core", ikBatchCore},
        {"ik/loop/core", ikLoopCore},         {"ik/loop/baseline", ikLoopBaseline},
    };
    for (const auto& b : many) {
        // Wall-clock time: the large core batches run on several threads.
        benchmark::RegisterBenchmark(b.name, b.fn)
            ->Arg(kSmallBatch)
            ->Arg(kLargeBatch)
            ->UseRealTime()
            ->Unit(benchmark::kMicrosecond)
            ->ComputeStatistics("min", fastest);
    }
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    const Inputs& in = inputs(); // draw and check the inputs before anything is timed
    std::fprintf(stderr, "deltalab_bench_kinematics: %zu inputs, core and baseline agree to %g\n",
                 in.angles.size(), kAgreementTolerance);
    registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
