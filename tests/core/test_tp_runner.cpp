#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/dry_run_port.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>

namespace deltalab::core::tp {
namespace {

Program parseOk(const std::string& text) {
    const ParseResult r = TpParser::parse(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.problems.front().toString());
    return r.program;
}

std::string readProgram(const std::string& name) {
    std::ifstream in(std::string(DELTALAB_TEST_DATA_DIR) + "/../../../resources/programs/" + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A runner on a dry-run port with a 2-row Position table.
struct Rig {
    explicit Rig(RunnerOptions options = {}, DryRunPort::Options portOptions = {})
        : port(portOptions)
        , runner(port, kin, options) {
        port.attach(&runner);
    }
    RunState run(const std::string& text, double limitS = 60) {
        EXPECT_EQ(runner.start(parseOk(text), points), RunResult::Ok);
        endS = DryRunPort::run(runner, port, 0.01, limitS);
        return runner.state();
    }
    std::size_t targets() const {
        std::size_t n = 0;
        for (const DryRunRecord& r : port.log()) {
            n += r.kind == DryRunRecord::Kind::Target ? 1 : 0;
        }
        return n;
    }
    DeltaKinematics kin;
    PointList points{{{"P[1]", {30, 30, 30}, {0, 0, 0}}, {"P[2]", {40, 20, 50}, {0, 0, 0}}}};
    DryRunPort port;
    ProgramRunner runner;
    double endS = 0;
};

TEST(ProgramRunner, LabelJumpsSkipAndLoopBack) {
    Rig rig;
    EXPECT_EQ(rig.run("R[1]=0 ;\n"
                      "LBL[1] ;\n"
                      "R[1]=R[1]+1 ;\n"
                      "IF R[1]<4,JMP LBL[1] ;\n"
                      "JMP LBL[2] ;\n"
                      "R[1]=100 ;\n"
                      "LBL[2] ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(1), 4.0);
}

TEST(ProgramRunner, ForLoopsCountWithRegisters) {
    Rig rig;
    EXPECT_EQ(rig.run("R[2]=0 ;\n"
                      "FOR R[1]=1 TO 10 ;\n"
                      "  FOR R[3]=3 DOWNTO 1 ;\n"
                      "    R[2]=R[2]+R[1]*R[3] ;\n"
                      "  ENDFOR ;\n"
                      "ENDFOR ;\n"
                      "R[4]=17 DIV 5 ;\nR[5]=17 MOD 5 ;\nR[6]=(1+2)*3 ;\n"
                      "FOR R[7]=5 TO 1 ;\nR[8]=1 ;\nENDFOR ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(2), 55.0 * 6.0);
    EXPECT_EQ(rig.runner.registerValue(1), 11.0); // one past the end, as on a controller
    EXPECT_EQ(rig.runner.registerValue(4), 3.0);
    EXPECT_EQ(rig.runner.registerValue(5), 2.0);
    EXPECT_EQ(rig.runner.registerValue(6), 9.0);
    EXPECT_EQ(rig.runner.registerValue(8), 0.0); // an empty FOR body never runs
}

struct SelectCase {
    double value;
    double expected;
};

class ProgramRunnerSelect : public ::testing::TestWithParam<SelectCase> {};

TEST_P(ProgramRunnerSelect, JumpsToTheMatchingCaseOrElse) {
    Rig rig;
    rig.runner.setRegister(1, GetParam().value);
    EXPECT_EQ(rig.run("SELECT R[1]=1,JMP LBL[1] ;\n"
                      "       =2,JMP LBL[2] ;\n"
                      "       ELSE,JMP LBL[3] ;\n"
                      "LBL[1] ;\nR[2]=10 ;\nEND ;\n"
                      "LBL[2] ;\nR[2]=20 ;\nEND ;\n"
                      "LBL[3] ;\nR[2]=30 ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(2), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(Values, ProgramRunnerSelect,
                         ::testing::Values(SelectCase{1, 10}, SelectCase{2, 20},
                                           SelectCase{7, 30}));

TEST(ProgramRunner, WaitForSecondsTakesThatLong) {
    Rig rig;
    EXPECT_EQ(rig.run("WAIT 1.5(sec) ;\nR[1]=1 ;\n"), RunState::Finished);
    EXPECT_NEAR(rig.endS, 1.5, 0.011);
}

TEST(ProgramRunner, WaitConditionGoesOnWhenTheInputComes) {
    Rig rig;
    rig.port.scheduleInput(2.0, IoSignal::RI, 1, true);
    EXPECT_EQ(rig.run("WAIT RI[1]=ON TIMEOUT,LBL[9] ;\nR[1]=1 ;\nEND ;\nLBL[9] ;\nR[1]=9 ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
    EXPECT_NEAR(rig.endS, 2.0, 0.011);
}

TEST(ProgramRunner, WaitTimeoutJumpsToItsLabel) {
    RunnerOptions options;
    options.waitTimeoutS = 3;
    Rig rig(options);
    EXPECT_EQ(rig.run("WAIT RI[1]=ON TIMEOUT,LBL[9] ;\nR[1]=1 ;\nEND ;\nLBL[9] ;\nR[1]=9 ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(1), 9.0);
    EXPECT_NEAR(rig.endS, 3.0, 0.011);
}

TEST(ProgramRunner, WaitTimeoutWithoutLabelIsAnErrorAtTheLine) {
    RunnerOptions options;
    options.waitTimeoutS = 2;
    Rig rig(options);
    EXPECT_EQ(rig.run("R[1]=1 ;\nWAIT DI[3]=ON ;\nR[1]=2 ;\n"), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "2:1: wait timeout after 2 s");
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
}

TEST(ProgramRunner, OutputWritesAreRecordedAndReadBack) {
    Rig rig;
    EXPECT_EQ(rig.run("RO[1]=ON ;\nDO[2]=ON ;\nRO[1]=OFF ;\nR[1]=DO[2]+RO[1] ;\n"
                      "DO[3]=PULSE,0.2sec ;\nWAIT 0.5(sec) ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.port.outputLog(), (std::vector<std::string>{"RO[1]=ON", "DO[2]=ON", "RO[1]=OFF",
                                                              "DO[3]=ON", "DO[3]=OFF"}));
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
}

TEST(ProgramRunner, JMoveGoesToTheTaughtAnglesAtThePercentOfMaxSpeed) {
    RunnerOptions options;
    options.maxJointSpeedDegPerS = {100, 100, 100};
    Rig rig(options);
    EXPECT_EQ(rig.run("J P[2] 50% FINE ;\n"), RunState::Finished);
    ASSERT_EQ(rig.targets(), 1u);
    const DryRunRecord& r = rig.port.log()[0];
    EXPECT_EQ(r.anglesDeg, JointAngles(40, 20, 50));
    // From (30, 30, 30): joint 3 moves furthest (20°) at 50 deg/s; the others are synchronised.
    EXPECT_NEAR(r.speedsDegPerS[2], 50.0, 1e-9);
    EXPECT_NEAR(r.speedsDegPerS[0], 25.0, 1e-9);
    EXPECT_NEAR(rig.endS, 0.4, 0.011);
}

TEST(ProgramRunner, LMoveStreamsTheStraightLineAtTheToolTipSpeed) {
    Rig rig;
    EXPECT_EQ(rig.run("/PROG LINE\n/MN\n 1: J P[1] 100% FINE ;\n 2: L P[2] 50mm/sec FINE ;\n/POS\n"
                      "P[1]{\n GP1:\n UF : 0, UT : 0,\n X = -40 mm, Y = 0 mm, Z = -230 mm\n};\n"
                      "P[2]{\n GP1:\n UF : 0, UT : 0,\n X = 40 mm, Y = 0 mm, Z = -230 mm\n};\n"
                      "/END\n"),
              RunState::Finished);
    // 80 mm in 5 mm targets after the J move; every target on the line.
    ASSERT_EQ(rig.targets(), 1u + 16u);
    for (std::size_t i = 1; i < rig.port.log().size(); ++i) {
        const Position p = rig.kin.forward(rig.port.log()[i].anglesDeg).position;
        EXPECT_NEAR(p.y(), 0.0, 1e-6);
        EXPECT_NEAR(p.z(), -230.0, 1e-6);
        EXPECT_NEAR(p.x(), -40.0 + 5.0 * static_cast<double>(i), 1e-6);
    }
    const double lStartS = rig.port.log()[1].timeS;
    EXPECT_NEAR(rig.endS - lStartS, 80.0 / 50.0, 0.2);
}

TEST(ProgramRunner, LMoveWhoseMiddleLeavesTheWorkspaceIsRefusedBeforeMoving) {
    // The path of test_cartesian_path.cpp: both ends reachable, the middle is not.
    Rig rig;
    EXPECT_EQ(rig.run("/PROG BAD\n/MN\n 1: J P[1] 100% FINE ;\n 2: L P[2] 100mm/sec FINE ;\n"
                      "/POS\n"
                      "P[1]{\n GP1:\n UF : 0, UT : 0,\n X = -50 mm, Y = -30 mm, Z = -110 mm\n};\n"
                      "P[2]{\n GP1:\n UF : 0, UT : 0,\n X = 50 mm, Y = -30 mm, Z = -110 mm\n};\n"
                      "/END\n"),
              RunState::Failed);
    EXPECT_EQ(rig.runner.error().pos.line, 4u);
    EXPECT_NE(rig.runner.error().message.find("position not reachable"), std::string::npos)
        << rig.runner.error().message;
    EXPECT_EQ(rig.targets(), 1u); // only the J move: nothing of the L move was sent
}

TEST(ProgramRunner, UntaughtPositionIsARunTimeErrorAtTheLine) {
    Rig rig;
    EXPECT_EQ(rig.run("R[1]=1 ;\nJ P[7] 50% FINE ;\n"), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "2:1: P[7] is not taught");
}

struct UnreachablePose {
    const char* name;
    const char* program;
    PointList points;  ///< the Position table
    const char* error; ///< RunError::toString()
};

class ProgramRunnerUnreachable : public ::testing::TestWithParam<UnreachablePose> {};

TEST_P(ProgramRunnerUnreachable, FailsAtTheMoveSayingWhyAndSendsNothing) {
    Rig rig;
    rig.points = GetParam().points;
    EXPECT_EQ(rig.run(GetParam().program), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), GetParam().error);
    EXPECT_EQ(rig.targets(), 0u);
}

const char* const kPosJ1At100 =
    "/PROG FAR\n/MN\n 1: J P[1] 50% FINE ;\n/POS\nP[1]{\n GP1:\n"
    " UF : 0, UT : 0,\n J1 = 100 deg, J2 = 30 deg, J3 = 30 deg\n};\n/END\n";
const char* const kPosAboveTheBase = "/PROG FAR\n/MN\n 1: J P[1] 50% FINE ;\n/POS\nP[1]{\n GP1:\n"
                                     " UF : 0, UT : 0,\n X = 0 mm, Y = 0 mm, Z = 50 mm\n};\n/END\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, ProgramRunnerUnreachable,
    ::testing::Values(
        UnreachablePose{"JointPosition",
                        kPosJ1At100,
                        {},
                        "3:5: P[1] is not reachable: joint 1 at 100.000 deg is outside its limits "
                        "[-20.000, 89.000] deg"},
        UnreachablePose{"WorldPosition",
                        kPosAboveTheBase,
                        {},
                        "3:5: P[1] is not reachable: above base: z must be < 0 (the effector hangs "
                        "below the base)"},
        UnreachablePose{"TableRow", "R[1]=1 ;\nJ P[1] 50% FINE ;\n",
                        PointList{{{"P[1]", {100, 30, 30}, {0, 0, 0}}}},
                        "2:1: P[1] is not reachable: joint 1 at 100.000 deg is outside its limits "
                        "[-20.000, 89.000] deg"},
        UnreachablePose{"JointRegister", "PR[1]=P[1] ;\nPR[1,1]=100 ;\nJ PR[1] 50% FINE ;\n",
                        PointList{{{"P[1]", {30, 30, 30}, {0, 0, 0}}}},
                        "3:1: PR[1] is not reachable: joint 1 at 100.000 deg is outside its limits "
                        "[-20.000, 89.000] deg"},
        UnreachablePose{"WorldRegister",
                        "PR[1,1]=0 ;\nPR[1,2]=0 ;\nPR[1,3]=50 ;\nJ PR[1] 50% FINE ;\n", PointList{},
                        "4:1: PR[1] is not reachable: above base: z must be < 0 (the effector "
                        "hangs below the base)"}),
    [](const ::testing::TestParamInfo<UnreachablePose>& p) { return p.param.name; });

TEST(ProgramRunner, APositionRecordedButNeverTaughtIsNotMovedTo) {
    // A controller writes ******** for a position that was declared but never taught. The
    // Position table's P[1] must not stand in for it: the program's /POS section decides.
    Rig rig;
    EXPECT_EQ(rig.run("/PROG UNTAUGHT\n/MN\n 1: J P[1] 50% FINE ;\n/POS\n"
                      "P[1]{\n GP1:\n UF : F, UT : F,\n X = ******** mm, Y = ******** mm, "
                      "Z = ******** mm\n};\n/END\n"),
              RunState::Failed);
    EXPECT_EQ(rig.runner.error().message, "P[1] is not taught");
    EXPECT_EQ(rig.targets(), 0u);
}

TEST(ProgramRunner, LinkLostDuringAMoveStopsTheProgramWithTheLine) {
    Rig rig;
    ASSERT_EQ(rig.runner.start(parseOk("R[1]=1 ;\nJ P[2] 10% FINE ;\nR[1]=2 ;\n"), rig.points),
              RunResult::Ok);
    rig.port.advance(0);
    rig.runner.tick(0);
    rig.port.advance(0.1);
    rig.runner.tick(0.1);
    ASSERT_EQ(rig.runner.state(), RunState::Running);
    rig.runner.onLinkLost();
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "2:1: link lost");
    DryRunPort::run(rig.runner, rig.port, 0.01, 10, 0.2);
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
    EXPECT_EQ(rig.runner.start(parseOk("R[1]=1 ;\n"), rig.points), RunResult::LinkDown);
}

TEST(ProgramRunner, InfiniteJumpLoopYieldsEveryTickAndAbortStopsIt) {
    RunnerOptions options;
    options.maxStatementsPerTick = 1000;
    Rig rig(options);
    ASSERT_EQ(rig.runner.start(parseOk("LBL[1] ;\nR[1]=R[1]+1 ;\nJMP LBL[1] ;\n"), rig.points),
              RunResult::Ok);
    rig.runner.tick(0);
    EXPECT_EQ(rig.runner.state(), RunState::Running);
    EXPECT_EQ(rig.runner.statementsExecuted(), 1000u);
    rig.runner.tick(0.01);
    EXPECT_EQ(rig.runner.statementsExecuted(), 2000u);
    EXPECT_EQ(rig.runner.abort(), RunResult::Ok);
    rig.runner.tick(0.02);
    EXPECT_EQ(rig.runner.state(), RunState::Aborted);
    EXPECT_EQ(rig.runner.statementsExecuted(), 2000u);
}

TEST(ProgramRunner, SingleStepExecutesOneStatement) {
    Rig rig;
    ASSERT_EQ(rig.runner.start(parseOk("R[1]=1 ;\n\nR[1]=2 ;\nJ P[2] 50% FINE ;\nR[1]=3 ;\n"),
                               rig.points, {}, true),
              RunResult::Ok);
    rig.runner.tick(0);
    EXPECT_EQ(rig.runner.registerValue(1), 0.0); // started paused
    ASSERT_EQ(rig.runner.step(), RunResult::Ok);
    rig.runner.tick(0.01);
    EXPECT_EQ(rig.runner.state(), RunState::Paused);
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
    ASSERT_EQ(rig.runner.step(), RunResult::Ok);
    rig.runner.tick(0.02);
    EXPECT_EQ(rig.runner.registerValue(1), 2.0); // the blank line is not a step
    ASSERT_EQ(rig.runner.step(), RunResult::Ok); // the move, until reached
    DryRunPort::run(rig.runner, rig.port, 0.01, 10, 0.03);
    EXPECT_EQ(rig.runner.state(), RunState::Paused);
    EXPECT_EQ(rig.targets(), 1u);
    EXPECT_EQ(rig.runner.registerValue(1), 2.0);
    EXPECT_EQ(rig.runner.currentPosition().line, 4u);
    ASSERT_EQ(rig.runner.resume(), RunResult::Ok);
    DryRunPort::run(rig.runner, rig.port, 0.01, 10, rig.port.now());
    EXPECT_EQ(rig.runner.state(), RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(1), 3.0);
}

TEST(ProgramRunner, PauseAbortAndCallReturn) {
    Rig rig;
    const Program sub = parseOk("/PROG SUB\n/MN\n 1: R[2]=R[2]+1 ;\n 2: END ;\n 3: R[2]=99 ;\n"
                                "/POS\n/END\n");
    ASSERT_EQ(rig.runner.start(parseOk("CALL SUB ;\nCALL SUB ;\nPAUSE ;\nR[1]=5 ;\nABORT ;\n"
                                       "R[1]=6 ;\n"),
                               rig.points,
                               [&sub](const std::string& name) {
                                   return name == "SUB" ? std::optional<Program>(sub)
                                                        : std::nullopt;
                               }),
              RunResult::Ok);
    rig.runner.tick(0);
    EXPECT_EQ(rig.runner.state(), RunState::Paused);
    EXPECT_EQ(rig.runner.registerValue(2), 2.0);
    ASSERT_EQ(rig.runner.resume(), RunResult::Ok);
    rig.runner.tick(0.01);
    EXPECT_EQ(rig.runner.state(), RunState::Aborted);
    EXPECT_EQ(rig.runner.registerValue(1), 5.0);
}

TEST(ProgramRunner, ThesisExampleDryRunsAsIs) {
    const PointList thesisPoints({{"Perch", {36.03, 36.03, 36.03}, {0, 0, 0}},
                                  {"P[2]", {69.133, 24.745, 66.44}, {0, 0, 0}}});
    const ParseResult parsed = TpParser::parse(readProgram("thesis_example.ls"));
    CheckOptions check;
    check.points = &thesisPoints;
    ASSERT_TRUE(TpChecker::check(parsed, check).empty());
    Rig rig;
    ASSERT_EQ(rig.runner.start(parsed.program, thesisPoints), RunResult::Ok);
    DryRunPort::run(rig.runner, rig.port, 0.01, 10);
    EXPECT_EQ(rig.runner.state(), RunState::Running); // JMP LBL[1] loops for ever
    EXPECT_EQ(rig.runner.userFrame(), 1);
    const std::vector<std::string> outputs = rig.port.outputLog();
    ASSERT_GE(outputs.size(), 6u);
    EXPECT_EQ(outputs[0], "RO[1]=ON");
    EXPECT_EQ(outputs[1], "RO[2]=OFF");
    EXPECT_EQ(outputs[2], "RO[3]=ON");
    EXPECT_EQ(rig.runner.abort(), RunResult::Ok);
}

struct Example {
    const char* file;
    bool sensor; ///< RI[1] on
    double r1;   ///< expected R[1] at the end
};

class ProgramRunnerExample : public ::testing::TestWithParam<Example> {};

TEST_P(ProgramRunnerExample, ShippedExampleDryRunsToTheEnd) {
    const ParseResult parsed = TpParser::parse(readProgram(GetParam().file));
    ASSERT_TRUE(TpChecker::check(parsed).empty());
    RunnerOptions options;
    options.waitTimeoutS = 5;
    Rig rig(options);
    rig.port.setInput(IoSignal::RI, 1, GetParam().sensor);
    ASSERT_EQ(rig.runner.start(parsed.program, {}), RunResult::Ok);
    DryRunPort::run(rig.runner, rig.port, 0.01, 120);
    EXPECT_EQ(rig.runner.state(), RunState::Finished) << rig.runner.error().toString();
    EXPECT_EQ(rig.runner.registerValue(1), GetParam().r1);
}

INSTANTIATE_TEST_SUITE_P(Examples, ProgramRunnerExample,
                         ::testing::Values(Example{"square.ls", false, 0},
                                           Example{"counter_loop.ls", false, 5},
                                           Example{"pick_and_place.ls", true, 3},
                                           Example{"pick_and_place.ls", false, 0}));

// ---- the features of real FANUC programs (docs/program-language.md, "Supported") ----

TEST(ProgramRunner, BlockIfRunsOneBranch) {
    for (const double r1 : {1.0, 2.0}) {
        Rig rig;
        rig.runner.setRegister(1, r1);
        EXPECT_EQ(rig.run("IF R[1]=1 THEN ;\nR[2]=10 ;\nELSE ;\nR[2]=20 ;\nENDIF ;\n"
                          "IF R[1]=2 THEN ;\nR[3]=30 ;\nENDIF ;\nR[4]=R[2]+R[3] ;\n"),
                  RunState::Finished);
        EXPECT_EQ(rig.runner.registerValue(4), r1 == 1 ? 10.0 : 50.0);
    }
}

TEST(ProgramRunner, FlagsBangAndLogicAssignmentsSetOutputs) {
    Rig rig;
    rig.port.setInput(IoSignal::DI, 1, true);
    EXPECT_EQ(rig.run("F[1]=(ON) ;\nF[2]=OFF ;\nRO[1]=(!RO[1]) ;\nDO[1]=(DI[1] AND F[1]) ;\n"
                      "DO[2]=(DI[1] AND F[2]) ;\nIF (F[1] AND !F[2]),JMP LBL[1] ;\nR[1]=99 ;\n"
                      "LBL[1] ;\n"),
              RunState::Finished);
    EXPECT_EQ(rig.port.outputLog(),
              (std::vector<std::string>{"RO[1]=ON", "DO[1]=ON", "DO[2]=OFF"}));
    EXPECT_EQ(rig.runner.registerValue(1), 0.0);
}

TEST(ProgramRunner, GroupOutputsWriteEightBitsAndGroupInputsReadThem) {
    Rig rig;
    rig.port.setInput(IoSignal::DI, 9, true);  // GI[2] bit 0
    rig.port.setInput(IoSignal::DI, 11, true); // GI[2] bit 2
    EXPECT_EQ(rig.run("GO[1]=5 ;\nR[1]=GI[2] ;\nR[2]=GO[1] ;\n"), RunState::Finished);
    const std::vector<std::string> log = rig.port.outputLog();
    ASSERT_EQ(log.size(), 8u);
    EXPECT_EQ(log[0], "DO[1]=ON");
    EXPECT_EQ(log[1], "DO[2]=OFF");
    EXPECT_EQ(log[2], "DO[3]=ON");
    EXPECT_EQ(log[7], "DO[8]=OFF");
    EXPECT_EQ(rig.runner.registerValue(1), 5.0);
    EXPECT_EQ(rig.runner.registerValue(2), 5.0);
    Rig big;
    EXPECT_EQ(big.run("GO[1]=256 ;\n"), RunState::Failed);
    EXPECT_EQ(big.runner.error().message, "GO[1]=256: a group output takes a whole number 0..255");
}

TEST(ProgramRunner, CallArgumentsAreTheCalleesAr) {
    Rig rig;
    const Program sub = parseOk("/PROG SUB\n/MN\n 1: R[1]=AR[1]*10+AR[2] ;\n/POS\n/END\n");
    ASSERT_EQ(rig.runner.start(parseOk("R[2]=3 ;\nCALL SUB(4,R[2]) ;\nCALL SUB(1) ;\n"), rig.points,
                               [&sub](const std::string& name) {
                                   return name == "SUB" ? std::optional<Program>(sub)
                                                        : std::nullopt;
                               }),
              RunResult::Ok);
    DryRunPort::run(rig.runner, rig.port, 0.01, 10);
    EXPECT_EQ(rig.runner.state(), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "3:5: AR[2] was not passed: the CALL gave 1 argument");
    EXPECT_EQ(rig.runner.registerValue(1), 43.0);
}

TEST(ProgramRunner, IfWithAnAssignmentRunsItOnlyWhenTheConditionHolds) {
    Rig rig;
    rig.port.setInput(IoSignal::DI, 1, true);
    EXPECT_EQ(
        rig.run("IF (DI[1] AND !F[2]),F[1]=(ON) ;\nIF (F[1]),R[1]=(R[1]+5) ;\n"
                "IF (DI[2]),R[2]=(7) ;\nIF (F[1]),DO[3]=(DI[1]) ;\nIF R[1]=5,PR[1,3]=(2) ;\n"),
        RunState::Finished);
    EXPECT_EQ(rig.runner.registerValue(1), 5.0);
    EXPECT_EQ(rig.runner.registerValue(2), 0.0);
    EXPECT_EQ(rig.runner.positionRegister(1).values[2], 2.0);
    EXPECT_EQ(rig.port.outputLog(), std::vector<std::string>{"DO[3]=ON"});
}

TEST(ProgramRunner, TimerMeasuresTheTimeBetweenStartAndStop) {
    Rig rig;
    EXPECT_EQ(rig.run("TIMER[1]=RESET ;\nTIMER[1]=START ;\nWAIT 1.5(sec) ;\nTIMER[1]=STOP ;\n"
                      "WAIT 1(sec) ;\nR[1]=TIMER[1] ;\n"),
              RunState::Finished);
    EXPECT_NEAR(rig.runner.registerValue(1), 1.5, 0.02);
}

TEST(ProgramRunner, UserAlarmStopsWithItsNumberAndPayloadIsRecorded) {
    Rig rig;
    EXPECT_EQ(rig.run("PAYLOAD[2] ;\nR[1]=1 ;\nUALM[3] ;\nR[1]=2 ;\n"), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "3:1: UALM[3]: user alarm");
    EXPECT_EQ(rig.runner.registerValue(1), 1.0);
}

TEST(ProgramRunner, SpeedFromARegisterIsReadWhenTheMoveStarts) {
    Rig rig;
    EXPECT_EQ(rig.run("R[5]=0 ;\nL P[2] R[5]mm/sec FINE ;\n"), RunState::Failed);
    EXPECT_EQ(rig.runner.error().toString(), "2:1: the speed R[5] = 0 must be greater than 0");
    Rig ok;
    EXPECT_EQ(ok.run("R[6]=40 ;\nJ P[2] R[6]% FINE ;\n"), RunState::Finished);
    EXPECT_EQ(ok.targets(), 1u);
}

TEST(ProgramRunner, SkipConditionEndsTheMoveOrJumpsWhenItNeverHolds) {
    // The sensor comes on early in the move: the move ends there and the next line runs.
    Rig early;
    early.port.scheduleInput(0.3, IoSignal::RI, 1, true);
    EXPECT_EQ(early.run("SKIP CONDITION RI[1]=ON ;\nJ P[2] 10% FINE Skip,LBL[9] ;\nR[1]=1 ;\n"
                        "END ;\nLBL[9] ;\nR[1]=9 ;\n"),
              RunState::Finished);
    EXPECT_EQ(early.runner.registerValue(1), 1.0);
    // Never on: at the end of the move the program jumps to LBL[9].
    Rig never;
    EXPECT_EQ(never.run("SKIP CONDITION RI[1]=ON ;\nJ P[2] 10% FINE Skip,LBL[9] ;\nR[1]=1 ;\n"
                        "END ;\nLBL[9] ;\nR[1]=9 ;\n"),
              RunState::Finished);
    EXPECT_EQ(never.runner.registerValue(1), 9.0);
    EXPECT_LT(early.endS, never.endS);
}

TEST(ProgramRunner, ToolOffsetMovesLikeOffsetOnTheDelta) {
    Rig offset, tool;
    const std::string pr = "PR[1,1]=0 ;\nPR[1,2]=0 ;\nPR[1,3]=10 ;\n";
    EXPECT_EQ(offset.run(pr + "L P[2] 100mm/sec FINE Offset,PR[1] ;\n"), RunState::Finished);
    EXPECT_EQ(tool.run(pr + "L P[2] 100mm/sec FINE Tool_Offset,PR[1] ACC80 ;\n"),
              RunState::Finished);
    ASSERT_FALSE(offset.port.log().empty());
    ASSERT_EQ(offset.port.log().size(), tool.port.log().size());
    EXPECT_TRUE(offset.port.log().back().anglesDeg.isApprox(tool.port.log().back().anglesDeg));
}

} // namespace
} // namespace deltalab::core::tp
