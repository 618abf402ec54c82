/// ProgramRunner's outputs and signals against a port that answers them later (or never), as a
/// robot does: a program is finished only when every output it wrote was acknowledged, a refused
/// or lost output fails the program at its own line, and a signal the robot does not have fails
/// the program at its line before anything is sent.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_parser.h>

namespace deltalab::core::tp {
namespace {

Program parseOk(const std::string& text) {
    const ParseResult r = TpParser::parse(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.problems.front().toString());
    return r.program;
}

/// A dry-run robot whose output writes stay unanswered until the test answers them, and which
/// may lack signals (as the original register block lacks everything but RO[1] and RI[1]).
class SlowOutputPort : public DryRunPort {
public:
    explicit SlowOutputPort(DryRunPort::Options options)
        : DryRunPort(options) {}

    struct Write {
        IoSignal signal;
        int index;
        bool on;
        std::uint32_t write;
    };

    void setOutput(IoSignal signal, int index, bool on, std::uint32_t write) override {
        writes.push_back({signal, index, on, write});
        targetsBefore.push_back(targetCount());
    }
    std::optional<std::string> signalProblem(IoSignal signal, int index) const override {
        if (originalBlock && !(index == 1 && (signal == IoSignal::RO || signal == IoSignal::RI))) {
            return std::string(toString(signal)) + "[" + std::to_string(index) + "] is missing";
        }
        return ProgramRobotPort::signalProblem(signal, index);
    }
    std::size_t targetCount() const {
        std::size_t n = 0;
        for (const DryRunRecord& r : log()) {
            n += r.kind == DryRunRecord::Kind::Target ? 1 : 0;
        }
        return n;
    }

    bool originalBlock = false;
    std::vector<Write> writes;
    std::vector<std::size_t> targetsBefore; ///< targets sent before each write
};

struct Rig {
    Rig()
        : port(instant())
        , runner(port, kin) {
        port.attach(&runner);
    }
    static DryRunPort::Options instant() {
        DryRunPort::Options o;
        o.instant = true;
        return o;
    }
    void start(const std::string& text) {
        ASSERT_EQ(runner.start(parseOk(text), points), RunResult::Ok);
    }
    /// Ticks a bounded number of times (10 ms apart) while the program runs.
    void tick(int times = 20) {
        for (int i = 0; i < times && runner.state() == RunState::Running; ++i) {
            t += 0.01;
            port.advance(t);
            runner.tick(t);
        }
    }
    DeltaKinematics kin;
    PointList points{{{"P[1]", {30, 30, 30}, {0, 0, 0}}, {"P[2]", {40, 20, 50}, {0, 0, 0}}}};
    SlowOutputPort port;
    ProgramRunner runner;
    double t = 0;
};

TEST(ProgramRunnerOutputs, AnOutputJustBeforeEndIsWaitedForUntilAcknowledged) {
    Rig rig;
    rig.start("RO[1]=ON ;\nEND ;\n");
    rig.tick();
    ASSERT_EQ(rig.port.writes.size(), 1u);
    EXPECT_EQ(rig.runner.state(), RunState::Running); // END reached, the output unanswered
    EXPECT_EQ(rig.runner.outputsUnacknowledged(), 1u);
    rig.runner.onOutputWritten(rig.port.writes[0].write, true, {});
    rig.tick(1);
    EXPECT_EQ(rig.runner.state(), RunState::Finished);
    EXPECT_EQ(rig.runner.statementsExecuted(), 2u);
}

TEST(ProgramRunnerOutputs, ARefusedOutputFailsTheProgramAtItsOwnLine) {
    Rig rig;
    rig.start("RO[1]=ON ;\nJ P[1] 100% FINE ;\nDO[2]=ON ;\nJ P[2] 100% FINE ;\nEND ;\n");
    rig.tick();
    ASSERT_EQ(rig.port.writes.size(), 2u); // the program went on past both outputs
    rig.runner.onOutputWritten(rig.port.writes[0].write, true, {});
    rig.runner.onOutputWritten(rig.port.writes[1].write, false, "exception 02");
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().pos.line, 3u);
    EXPECT_EQ(rig.runner.currentPosition().line, 3u);
    EXPECT_EQ(rig.runner.error().message,
              "DO[2]=ON was not acknowledged by the robot: exception 02");
}

TEST(ProgramRunnerOutputs, ALinkLostWithAnOutputUnansweredFailsAtTheOutputsLine) {
    Rig rig;
    rig.start("RO[1]=ON ;\nRO[1]=OFF ;\nWAIT 5.0(sec) ;\nEND ;\n");
    rig.tick();
    ASSERT_EQ(rig.port.writes.size(), 2u);
    rig.runner.onOutputWritten(rig.port.writes[0].write, true, {});
    rig.runner.onLinkLost();
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().pos.line, 2u);
    EXPECT_EQ(rig.runner.error().message, "RO[1]=OFF was not acknowledged: link lost");
}

TEST(ProgramRunnerOutputs, OutputsAndTargetsAreIssuedInProgramOrder) {
    Rig rig;
    rig.start("RO[1]=ON ;\nRO[2]=OFF ;\nRO[3]=ON ;\nJ P[1] 100% FINE ;\nDO[1]=ON ;\n"
              "L P[2] 100mm/sec FINE ;\nDO[1]=OFF ;\nEND ;\n");
    rig.tick(200);
    ASSERT_EQ(rig.port.writes.size(), 5u);
    // Three outputs before the first target, one after the J, one after the whole L stream.
    EXPECT_EQ(rig.port.targetsBefore[0], 0u);
    EXPECT_EQ(rig.port.targetsBefore[2], 0u);
    EXPECT_EQ(rig.port.targetsBefore[3], 1u);
    EXPECT_EQ(rig.port.targetsBefore[4], rig.port.targetCount());
    EXPECT_GT(rig.port.targetCount(), 2u);
    for (const auto& w : rig.port.writes) {
        rig.runner.onOutputWritten(w.write, true, {});
    }
    rig.tick(2);
    EXPECT_EQ(rig.runner.state(), RunState::Finished);
}

TEST(ProgramRunnerOutputs, APulseEndsBeforeTheProgramIsFinished) {
    Rig rig;
    rig.start("RO[2]=PULSE,0.2sec ;\nEND ;\n");
    for (int i = 0; i < 100 && rig.runner.state() == RunState::Running; ++i) {
        rig.tick(1);
        for (const auto& w : rig.port.writes) {
            rig.runner.onOutputWritten(w.write, true, {});
        }
    }
    EXPECT_EQ(rig.runner.state(), RunState::Finished);
    ASSERT_EQ(rig.port.writes.size(), 2u);
    EXPECT_TRUE(rig.port.writes[0].on);
    EXPECT_FALSE(rig.port.writes[1].on); // the end of the pulse reached the robot
    EXPECT_GE(rig.t, 0.2);
}

struct MissingCase {
    const char* name;
    const char* program;
    std::size_t line;
    const char* message;
};

class ProgramRunnerMissingSignal : public ::testing::TestWithParam<MissingCase> {};

TEST_P(ProgramRunnerMissingSignal, FailsAtItsLineBeforeAnythingIsSent) {
    Rig rig;
    rig.port.originalBlock = true;
    rig.start(GetParam().program);
    rig.tick();
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().pos.line, GetParam().line);
    EXPECT_EQ(rig.runner.error().message, GetParam().message);
    EXPECT_TRUE(rig.port.log().empty());  // no target
    EXPECT_TRUE(rig.port.writes.empty()); // no output, not even RO[1] on line 1
}

INSTANTIATE_TEST_SUITE_P(
    OriginalBlock, ProgramRunnerMissingSignal,
    ::testing::Values(MissingCase{"RobotOutput", "RO[1]=ON ;\nJ P[1] 100% FINE ;\nRO[3]=ON ;\n", 3,
                                  "RO[3] is missing"},
                      MissingCase{"DigitalOutput", "RO[1]=ON ;\nJ P[1] 100% FINE ;\nDO[1]=OFF ;\n",
                                  3, "DO[1] is missing"},
                      MissingCase{"WaitOnRobotInput", "RO[1]=ON ;\nWAIT RI[2]=ON ;\n", 2,
                                  "RI[2] is missing"},
                      MissingCase{"ConditionOnDigitalInput",
                                  "RO[1]=ON ;\nLBL[1] ;\nIF (R[1]>2 AND DI[4]=OFF),JMP LBL[1] ;\n",
                                  3, "DI[4] is missing"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(ProgramRunnerSignals, OutsideTheFullMapIsAlsoRefusedAtRunTime) {
    Rig rig;
    rig.start("RO[1]=ON ;\nDO[17]=ON ;\n");
    rig.tick();
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().pos.line, 2u);
    EXPECT_EQ(rig.runner.error().message, "DO[17] is not in the register map (DO[1..16])");
    EXPECT_TRUE(rig.port.writes.empty());
}

} // namespace
} // namespace deltalab::core::tp
