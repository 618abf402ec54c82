// The shipped example programs (resources/programs) do what their COMMENT says on the lab robot:
// each runs on a dry-run port (the robot's pose interpolated along every joint target) and the
// effector path traced from it is checked against the program's own claim.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/point_csv.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>

namespace deltalab::core::tp {
namespace {

const std::string kPrograms = std::string(DELTALAB_TEST_DATA_DIR) + "/../../../resources/programs/";

std::string readProgram(const std::string& name) {
    std::ifstream in(kPrograms + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// One output write and where the effector was when it was written.
struct OutputAt {
    std::string output; ///< "RO[1]=ON"
    Position where;     ///< [mm]
};

/// A program run to its end on a dry-run port, the effector's position sampled every step.
struct ExampleRun {
    DeltaKinematics kin; // the lab robot
    DryRunPort port;
    ProgramRunner runner{port, kin, options()};
    std::vector<Position> path; ///< [mm], one per step
    std::vector<OutputAt> outputs;
    /// The sensor RI[1] goes off after this many `RO[1]=ON` (the parts run out); -1: never.
    int sensorOffAfterGrips = -1;

    static RunnerOptions options() {
        RunnerOptions o;
        o.waitTimeoutS = 5;
        return o;
    }

    ExampleRun() { port.attach(&runner); }

    /// Parses, checks and runs `file` with `points`, sampling every `stepS` [s] up to `limitS`.
    void run(const std::string& file, const PointList& points = {}, double stepS = 0.001,
             double limitS = 120) {
        const ParseResult parsed = TpParser::parse(readProgram(file));
        ASSERT_TRUE(parsed.ok()) << file;
        CheckOptions check;
        check.points = &points;
        ASSERT_TRUE(TpChecker::check(parsed, check).empty()) << file;
        ASSERT_EQ(runner.start(parsed.program, points), RunResult::Ok);
        std::size_t logged = 0;
        double t = 0;
        for (int i = 0; runner.state() == RunState::Running && t < limitS; ++i) {
            t = i * stepS;
            port.advance(t);
            runner.tick(t);
            const Position here = kin.forward(port.currentAngles()).position;
            path.push_back(here);
            for (; logged < port.log().size(); ++logged) {
                const DryRunRecord& r = port.log()[logged];
                if (r.kind == DryRunRecord::Kind::Output) {
                    outputs.push_back({std::string(toString(r.signal)) + "[" +
                                           std::to_string(r.index) + "]=" + (r.on ? "ON" : "OFF"),
                                       here});
                    if (outputs.back().output == "RO[1]=ON" && --sensorOffAfterGrips == 0) {
                        port.setInput(IoSignal::RI, 1, false);
                    }
                }
            }
        }
    }

    /// The closest the traced path came to `p` [mm].
    double closestApproach(const Position& p) const {
        double best = std::numeric_limits<double>::infinity();
        for (const Position& q : path) {
            best = std::min(best, (q - p).norm());
        }
        return best;
    }

    /// Where the effector is for a /POS entry or Position-table row of `program`.
    Position at(const JointAngles& a) const { return kin.forward(a).position; }
};

/// Distance from `p` to the segment a–b [mm].
double distanceToSegment(const Position& p, const Position& a, const Position& b) {
    const Eigen::Vector3d ab = b - a;
    const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (a + s * ab - p).norm();
}

// ---- square.ls: "A 80 mm square in L moves at z = -230 mm" ----

constexpr double kSideMm = 80.0;
constexpr double kPlaneZMm = -230.0;

/// How far short of a CNTk corner the path may turn: the runner switches to the next move once
/// (1 − k/200) of the last streamed piece's time has passed (docs/program-language.md, FINE /
/// CNT), so at most k/200 of that piece [mm] is left out; FINE leaves nothing.
double cntRoundingMm(const MotionStatement& m) {
    return m.fine ? 0.0 : m.cnt / 200.0 * RunnerOptions{}.streamStepMm;
}

TEST(SquareExample, IsFourLMovesAroundAnEightyMillimetreSquareAtZMinus230) {
    const ParseResult parsed = TpParser::parse(readProgram("square.ls"));
    ASSERT_TRUE(parsed.ok());
    std::vector<Position> corners;
    for (int n = 1; n <= 4; ++n) {
        const PositionEntry* p = parsed.program.position(n);
        ASSERT_NE(p, nullptr) << "P[" << n << "]";
        ASSERT_FALSE(p->joint) << "P[" << n << "]";
        corners.push_back(p->values);
    }
    for (std::size_t i = 0; i < 4; ++i) {
        const Position& a = corners[i];
        const Position& b = corners[(i + 1) % 4];
        const Position& c = corners[(i + 2) % 4];
        EXPECT_NEAR(a.z(), kPlaneZMm, 1e-9);
        EXPECT_NEAR((b - a).norm(), kSideMm, 1e-9) << "side " << i + 1;
        EXPECT_NEAR((b - a).dot(c - b), 0.0, 1e-9) << "corner " << i + 2 << " is square";
    }
}

TEST(SquareExample, TracedPathPassesEachCornerWithinItsCntRoundingAndStaysOnTheSquare) {
    const ParseResult parsed = TpParser::parse(readProgram("square.ls"));
    ASSERT_TRUE(parsed.ok());
    ExampleRun run;
    ASSERT_NO_FATAL_FAILURE(run.run("square.ls"));
    ASSERT_EQ(run.runner.state(), RunState::Finished) << run.runner.error().toString();

    // The motion lines in order: J to Corner A, then L to B, C, D and back to A.
    std::vector<const MotionStatement*> moves;
    for (const ProgramLine& line : parsed.program.lines) {
        if (const auto* m = line.statement.as<MotionStatement>()) {
            moves.push_back(m);
        }
    }
    ASSERT_EQ(moves.size(), 5u);
    EXPECT_EQ(moves[0]->type, MotionType::Joint);
    for (std::size_t i = 1; i < moves.size(); ++i) {
        EXPECT_EQ(moves[i]->type, MotionType::Linear) << "move " << i + 1;
    }
    const auto corner = [&](const MotionStatement* m) {
        return Position(parsed.program.position(m->target.index)->values);
    };

    // Every corner is passed within its termination's rounding (FINE: reached).
    for (const MotionStatement* m : moves) {
        const Position c = corner(m);
        EXPECT_LE(run.closestApproach(c), cntRoundingMm(*m) + 1e-6)
            << "P[" << m->target.index << "] at (" << c.transpose() << ")";
    }
    // The first of those corners (a CNT50) is not met exactly: the rounding is real.
    EXPECT_GT(run.closestApproach(corner(moves[1])), 0.1);
    EXPECT_NEAR((run.path.back() - corner(moves[4])).norm(), 0.0, 1e-6);

    // From the moment Corner A is reached, the path is the square's perimeter in its plane:
    // never farther from an edge than the largest rounding (a corner cut), at z = -230 mm.
    const Position a = corner(moves[0]);
    const auto start = std::find_if(run.path.begin(), run.path.end(),
                                    [&](const Position& p) { return (p - a).norm() < 1e-6; });
    ASSERT_NE(start, run.path.end());
    double worstEdge = 0, worstZ = 0;
    Position lo = *start, hi = *start;
    for (auto it = start; it != run.path.end(); ++it) {
        double edge = std::numeric_limits<double>::infinity();
        for (std::size_t i = 1; i < moves.size(); ++i) {
            edge = std::min(edge, distanceToSegment(*it, corner(moves[i - 1]), corner(moves[i])));
        }
        worstEdge = std::max(worstEdge, edge);
        worstZ = std::max(worstZ, std::abs(it->z() - kPlaneZMm));
        lo = lo.cwiseMin(*it);
        hi = hi.cwiseMax(*it);
    }
    EXPECT_LE(worstEdge, cntRoundingMm(*moves[1]) + 0.05); // joint-space pieces bow a little
    EXPECT_LE(worstZ, 0.05);
    EXPECT_NEAR(hi.x() - lo.x(), kSideMm, cntRoundingMm(*moves[1]));
    EXPECT_NEAR(hi.y() - lo.y(), kSideMm, cntRoundingMm(*moves[1]));
}

// ---- counter_loop.ls: "Five back-and-forth strokes counted in R[1]; R[2] sums the strokes" ----

TEST(CounterLoopExample, MakesFiveStrokesCountsThemAndSumsOneToFive) {
    ExampleRun run;
    ASSERT_NO_FATAL_FAILURE(run.run("counter_loop.ls"));
    ASSERT_EQ(run.runner.state(), RunState::Finished) << run.runner.error().toString();
    EXPECT_EQ(run.runner.registerValue(1), 5.0);
    EXPECT_EQ(run.runner.registerValue(2), 15.0); // 1 + 2 + 3 + 4 + 5: not the ABORT branch
    // A stroke is Left (x = -60) and back from Right (x = +60): the path turns round ten times,
    // alternately on each side. CNT100 turns before the point (it cuts up to the last half of
    // a move's time), but every turn is still past the middle, farther than half-way out.
    std::vector<double> turns;
    for (std::size_t i = 1; i + 1 < run.path.size(); ++i) {
        const double dx0 = run.path[i].x() - run.path[i - 1].x();
        const double dx1 = run.path[i + 1].x() - run.path[i].x();
        if ((dx0 > 1e-9 && dx1 < -1e-9) || (dx0 < -1e-9 && dx1 > 1e-9)) {
            turns.push_back(run.path[i].x());
        }
    }
    ASSERT_EQ(turns.size(), 10u);
    for (std::size_t i = 0; i < turns.size(); ++i) {
        if (i % 2 == 0) {
            EXPECT_LT(turns[i], -30.0) << "turn " << i + 1 << " at Left";
        } else {
            EXPECT_GT(turns[i], 30.0) << "turn " << i + 1 << " at Right";
        }
    }
    // LBL[1:Done]: the last move (FINE) ends exactly at Left.
    EXPECT_LE((run.path.back() - Position(-60, 0, -230)).norm(), 1e-3);
}

// ---- pick_and_place.ls: "Pick the table's three parts into the bin with the suction gripper
// RO[1]" ----

// Where its /POS joint angles put the effector on the lab robot (`deltactl fk`) [mm]: 5 mm
// above the middle part of deltasim's table scene, and over the middle of its bin.
const Position kHome(0, 0, -180);
const Position kPick(40, 0, -265);
const Position kPlace(-45, 0, -248);
// Part n (0-based) is picked PR[1] = 30·n − 30 and placed PR[2] = 25·n − 25 along y from them.
Position pickOf(int part) {
    return kPick + Position(0, 30.0 * part - 30, 0);
}
Position placeOf(int part) {
    return kPlace + Position(0, 25.0 * part - 25, 0);
}
constexpr double kFkMm = 0.01; // the /POS angles are written to 0.001 deg

struct PickCase {
    const char* name;
    bool sensorAtStart;      ///< RI[1] when the program starts
    int sensorOffAfterGrips; ///< the parts run out after this many grips (-1: never)
    int parts;               ///< parts picked and placed
};

class PickAndPlaceExample : public ::testing::TestWithParam<PickCase> {};

TEST_P(PickAndPlaceExample, GripsAtThePickReleasesAtThePlaceWhileTheSensorSeesParts) {
    ExampleRun run;
    run.port.setInput(IoSignal::RI, 1, GetParam().sensorAtStart);
    run.sensorOffAfterGrips = GetParam().sensorOffAfterGrips;
    ASSERT_NO_FATAL_FAILURE(run.run("pick_and_place.ls"));
    ASSERT_EQ(run.runner.state(), RunState::Finished) << run.runner.error().toString();
    EXPECT_EQ(run.runner.registerValue(1), GetParam().parts);

    // RO[1]=OFF first, then per part: ON at the pick, OFF at the place, the robot standing.
    ASSERT_EQ(run.outputs.size(), 1u + 2u * static_cast<std::size_t>(GetParam().parts));
    EXPECT_EQ(run.outputs[0].output, "RO[1]=OFF");
    for (int part = 0; part < GetParam().parts; ++part) {
        const OutputAt& grip = run.outputs[1 + 2 * static_cast<std::size_t>(part)];
        const OutputAt& release = run.outputs[2 + 2 * static_cast<std::size_t>(part)];
        EXPECT_EQ(grip.output, "RO[1]=ON") << "part " << part + 1;
        EXPECT_LE((grip.where - pickOf(part)).norm(), kFkMm) << "part " << part + 1;
        EXPECT_EQ(release.output, "RO[1]=OFF") << "part " << part + 1;
        EXPECT_LE((release.where - placeOf(part)).norm(), kFkMm) << "part " << part + 1;
    }
    // Every way out of the program ends at Home.
    EXPECT_LE((run.path.back() - kHome).norm(), kFkMm);
}

INSTANTIATE_TEST_SUITE_P(Sensor, PickAndPlaceExample,
                         ::testing::Values(PickCase{"PartsKeepComing", true, -1, 3},
                                           PickCase{"PartsRunOutAfterTwo", true, 2, 2},
                                           PickCase{"NoPartAtAll", false, -1, 0}),
                         [](const ::testing::TestParamInfo<PickCase>& c) {
                             return std::string(c.param.name);
                         });

// ---- thesis_example.ls with thesis_points.csv: its notes say what each line does ----

TEST(ThesisExample, PointListLoadsAndTheProgramLoopsThroughItsOutputsAndMoves) {
    DeltaKinematics kin;
    const PointCsvReadResult csv = PointCsv::read(kPrograms + "thesis_points.csv", kin);
    ASSERT_TRUE(csv.ok) << csv.error.toString();
    ASSERT_EQ(csv.points.size(), 2u);

    ExampleRun run;
    ASSERT_NO_FATAL_FAILURE(run.run("thesis_example.ls", csv.points, 0.001, 10));
    // JMP LBL[1] loops for ever: still running at the limit, having gone round several times.
    EXPECT_EQ(run.runner.state(), RunState::Running) << run.runner.error().toString();
    EXPECT_EQ(run.runner.userFrame(), 1);
    ASSERT_GE(run.outputs.size(), 6u);
    EXPECT_EQ(run.outputs.size() % 3, 0u);
    for (std::size_t i = 0; i < run.outputs.size(); ++i) {
        EXPECT_EQ(run.outputs[i].output,
                  (std::vector<std::string>{"RO[1]=ON", "RO[2]=OFF", "RO[3]=ON"}[i % 3]));
    }
    // "jog to a recorded position at 50%": the first J move's slowest joint at half its limit.
    const DryRunRecord& first = run.port.log().front();
    ASSERT_EQ(first.kind, DryRunRecord::Kind::Target);
    EXPECT_NEAR(first.speedsDegPerS.maxCoeff(), 0.5 * RunnerOptions{}.maxJointSpeedDegPerS[0],
                1e-9);
    // "linear move to a recorded position" FINE: P[2] (row 2) is reached exactly each round.
    const Position p2 = kin.forward(csv.points[1].anglesDeg).position;
    EXPECT_LE(run.closestApproach(p2), 1e-6);
}

} // namespace
} // namespace deltalab::core::tp
