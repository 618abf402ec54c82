#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/tp_checker.h>

namespace deltalab::core::tp {
namespace {

PointList twoPoints() {
    return PointList({{"P[1]", {30, 30, 30}, {0, 0, 0}}, {"P[2]", {40, 20, 50}, {0, 0, 0}}});
}

std::vector<Problem> checkText(const std::string& text) {
    const PointList points = twoPoints();
    CheckOptions options;
    options.points = &points;
    options.programExists = [](const std::string& name) { return name == "GRIP"; };
    return TpChecker::check(TpParser::parse(text), options);
}

struct StaticCase {
    const char* name;
    const char* source;
    std::size_t line;
    std::size_t column;
    const char* message;
};

void PrintTo(const StaticCase& c, std::ostream* os) {
    *os << c.name;
}

class TpCheckerCase : public ::testing::TestWithParam<StaticCase> {};

TEST_P(TpCheckerCase, ReportsTheOneProblemAtItsPlace) {
    const StaticCase& c = GetParam();
    const std::vector<Problem> problems = checkText(c.source);
    ASSERT_EQ(problems.size(), 1u) << (problems.empty() ? "" : problems[1].toString());
    EXPECT_EQ(problems[0].toString(),
              std::to_string(c.line) + ":" + std::to_string(c.column) + ": " + c.message);
}

INSTANTIATE_TEST_SUITE_P(
    StaticErrors, TpCheckerCase,
    ::testing::Values(
        StaticCase{"Syntax", "J P[1] 50 FINE ;\n", 1, 11,
                   "expected a speed unit (%, mm/sec or cm/min), found 'FINE'"},
        StaticCase{"UnknownLabel", "LBL[1] ;\nJMP LBL[2] ;\n", 2, 9, "unknown label LBL[2]"},
        StaticCase{"UnknownLabelInIf", "LBL[1] ;\nIF R[1]=1,JMP LBL[4] ;\n", 2, 19,
                   "unknown label LBL[4]"},
        StaticCase{"UnknownTimeoutLabel", "WAIT RI[1]=ON TIMEOUT,LBL[8] ;\n", 1, 27,
                   "unknown label LBL[8]"},
        StaticCase{"DuplicateLabel", "LBL[1] ;\nR[1]=1 ;\nLBL[1:again] ;\n", 3, 5,
                   "duplicate label LBL[1] (first on line 1)"},
        StaticCase{"PNotInTable", "J P[3] 50% FINE ;\n", 1, 3,
                   "P[3] is not taught (no /POS section and the Position table has 2 rows)"},
        StaticCase{"PNotInPos",
                   "/PROG A\n/MN\n 1: J P[2] 50% FINE ;\n/POS\nP[1]{\n GP1:\n UF : 0, UT : 0,\n"
                   " J1 = 1 deg, J2 = 2 deg, J3 = 3 deg\n};\n/END\n",
                   3, 7, "P[2] is not taught (not in the program's /POS section)"},
        StaticCase{"PrFromUntaughtP", "PR[1]=P[5] ;\n", 1, 7,
                   "P[5] is not taught (no /POS section and the Position table has 2 rows)"},
        StaticCase{"JInMmPerSec", "J P[1] 100mm/sec FINE ;\n", 1, 8,
                   "J speed must be in %, not mm/sec"},
        StaticCase{"LInPercent", "L P[1] 50% FINE ;\n", 1, 8,
                   "L speed must be in mm/sec or cm/min, not %"},
        StaticCase{"JAbove100", "J P[1] 150% FINE ;\n", 1, 8, "J speed 150% is above 100%"},
        StaticCase{"ZeroSpeed", "L P[1] 0mm/sec FINE ;\n", 1, 8, "speed must be greater than 0"},
        StaticCase{"CntAbove100", "L P[1] 100mm/sec CNT101 ;\n", 1, 18, "CNT101 is outside 0..100"},
        StaticCase{"IndexZeroP", "J P[0] 50% FINE ;\n", 1, 3,
                   "index 0: P[0] does not exist, indices start at 1"},
        StaticCase{"IndexZeroR", "R[0]=1 ;\n", 1, 3,
                   "index 0: R[0] does not exist, indices start at 1"},
        StaticCase{"IndexZeroInExpr", "R[1]=DI[0] ;\n", 1, 6,
                   "index 0: DI[0] does not exist, indices start at 1"},
        StaticCase{"IndexZeroOutput", "RO[0]=ON ;\n", 1, 4,
                   "index 0: RO[0] does not exist, indices start at 1"},
        StaticCase{"IndexZeroLabel", "LBL[0] ;\n", 1, 5,
                   "index 0: LBL[0] does not exist, indices start at 1"},
        StaticCase{"PrElement", "PR[1,7]=0 ;\n", 1, 4, "PR element 7 is outside 1..6"},
        StaticCase{"Override", "OVERRIDE=0% ;\n", 1, 10, "OVERRIDE must be 1..100%"},
        StaticCase{"EndforWithoutFor", "R[1]=0 ;\nENDFOR ;\n", 2, 1, "ENDFOR without FOR"},
        StaticCase{"ForWithoutEndfor", "FOR R[1]=1 TO 3 ;\nR[2]=R[1] ;\n", 1, 1,
                   "FOR without ENDFOR"},
        StaticCase{"CaseOutsideSelect", "R[1]=1 ;\n=2,JMP LBL[1] ;\nLBL[1] ;\n", 2, 1,
                   "a SELECT case ('=value, …') outside a SELECT"},
        StaticCase{"UnknownCall", "CALL PLACE ;\n", 1, 6, "unknown program 'PLACE'"},
        StaticCase{"UnknownCallInIf", "IF RI[1]=ON,CALL NOPE ;\n", 1, 18, "unknown program 'NOPE'"},
        // I/O outside the register map (docs/register-map.md): RO 1..8, DO 1..16, DI 1..16, RI 1.
        StaticCase{"DoPastMap", "DO[17]=ON ;\n", 1, 4,
                   "DO[17] is not supported by DeltaLab (the virtual robot has DO[1]..DO[16])"},
        StaticCase{"DoFarPastMap", "DO[65536]=OFF ;\n", 1, 4,
                   "DO[65536] is not supported by DeltaLab (the virtual robot has DO[1]..DO[16])"},
        StaticCase{"RoPastMap", "RO[9]=PULSE ;\n", 1, 4,
                   "RO[9] is not supported by DeltaLab (the virtual robot has RO[1]..RO[8])"},
        StaticCase{"WaitDiPastMap", "WAIT DI[17]=ON ;\n", 1, 6,
                   "DI[17] is not supported by DeltaLab (the virtual robot has DI[1]..DI[16])"},
        StaticCase{"WaitRiPastMap", "WAIT RI[2]=ON ;\n", 1, 6,
                   "RI[2] is not supported by DeltaLab (the virtual robot has RI[1] only)"},
        StaticCase{"ReadRoPastMapInExpr", "R[1]=RO[9]+DI[16] ;\n", 1, 6,
                   "RO[9] is not supported by DeltaLab (the virtual robot has RO[1]..RO[8])"},
        // A jump into a FOR body would run its ENDFOR without the FOR.
        StaticCase{"JumpIntoFor",
                   "JMP LBL[1] ;\nFOR R[1]=1 TO 3 ;\nLBL[1] ;\nR[2]=R[1] ;\nENDFOR ;\n", 1, 9,
                   "jump into the FOR loop of line 2 from outside it: its ENDFOR would run "
                   "without the FOR (jump to a label before the FOR instead)"},
        StaticCase{"BackwardJumpIntoFor",
                   "FOR R[1]=1 TO 3 ;\nLBL[1] ;\nENDFOR ;\nIF R[1]<9,JMP LBL[1] ;\n", 4, 19,
                   "jump into the FOR loop of line 1 from outside it: its ENDFOR would run "
                   "without the FOR (jump to a label before the FOR instead)"},
        StaticCase{"TimeoutIntoInnerFor",
                   "FOR R[1]=1 TO 3 ;\nWAIT DI[1]=ON TIMEOUT,LBL[2] ;\nFOR R[2]=1 TO 2 ;\n"
                   "LBL[2] ;\nENDFOR ;\nENDFOR ;\n",
                   2, 27,
                   "jump into the FOR loop of line 3 from outside it: its ENDFOR would run "
                   "without the FOR (jump to a label before the FOR instead)"}));

TEST(TpChecker, CleanProgramsHaveNoProblems) {
    EXPECT_TRUE(checkText("LBL[1] ;\nJ P[1] 50% CNT100 ;\nL P[2] 100mm/sec FINE ;\nCALL GRIP ;\n"
                          "FOR R[1]=1 TO 3 ;\nFOR R[2]=1 TO 2 ;\nENDFOR ;\nENDFOR ;\n"
                          "SELECT R[1]=1,JMP LBL[1] ;\n=2,JMP LBL[1] ;\nELSE,CALL GRIP ;\n"
                          "WAIT RI[1]=ON TIMEOUT,LBL[1] ;\nJMP LBL[1] ;\n")
                    .empty());
}

TEST(TpChecker, IoAtTheEdgesOfTheMapAndJumpsWithinOrOutOfLoopsAreFine) {
    EXPECT_TRUE(checkText("RO[8]=ON ;\nDO[16]=OFF ;\nWAIT DI[16]=ON ;\nWAIT RI[1]=OFF ;\n"
                          "R[1]=RO[1]+DO[1]+DI[1] ;\n")
                    .empty());
    EXPECT_TRUE(checkText("LBL[1] ;\nFOR R[1]=1 TO 3 ;\nLBL[2] ;\nIF R[1]=2,JMP LBL[3] ;\n"
                          "IF R[2]=1,JMP LBL[2] ;\nENDFOR ;\nLBL[3] ;\nJMP LBL[1] ;\n")
                    .empty());
}

TEST(TpChecker, SignalsOutsideTheMapAreRefusedOncePerKindWhereTheFirstIsUsed) {
    const std::vector<Problem> problems = checkText(
        "DO[49]=ON ;\nWAIT DI[20]=ON ;\nDO[49]=OFF ;\nR[1]=DI[21] ;\nDO[50]=ON ;\nGO[3]=5 ;\n");
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_EQ(problems[0].toString(),
              "1:4: DO[49] is not supported by DeltaLab (the virtual robot has DO[1]..DO[16])");
    EXPECT_EQ(problems[1].toString(),
              "2:6: DI[20] is not supported by DeltaLab (the virtual robot has DI[1]..DI[16])");
    EXPECT_EQ(problems[2].toString(),
              "6:4: GO[3] is not supported by DeltaLab (the virtual robot has GO[1]..GO[2])");
    for (const Problem& p : problems) {
        EXPECT_EQ(p.severity, Severity::Unsupported);
    }
    EXPECT_EQ(problems[0].feature, "DO[] beyond DO[16]");
}

TEST(TpChecker, SignalsOutsideTheMapAreReportedBesideTheParsersRefusals) {
    // Both causes at once, each once.
    const ParseResult parsed =
        TpParser::parse("SPOT[1] ;\nDO[30]=ON ;\nDO[31]=ON ;\nWAIT DI[1]=ON ;\n");
    const std::vector<Problem> problems = TpChecker::check(parsed);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].pos.line, 1u);
    EXPECT_EQ(problems[1].toString(),
              "2:4: DO[30] is not supported by DeltaLab (the virtual robot has DO[1]..DO[16])");
}

TEST(TpChecker, ProgramMayCallItselfWithoutResolver) {
    const ParseResult r = TpParser::parse("/PROG MAIN\n/MN\n 1: CALL MAIN ;\n/POS\n/END\n");
    EXPECT_TRUE(TpChecker::check(r).empty());
    EXPECT_EQ(TpChecker::check(TpParser::parse("CALL OTHER ;\n")).size(), 1u);
}

TEST(TpChecker, ReportsEveryProblemInSourceOrder) {
    const std::vector<Problem> problems =
        checkText("J P[9] 10mm/sec CNT200 ;\nMOVE ;\nJMP LBL[3] ;\nENDFOR ;\n");
    ASSERT_EQ(problems.size(), 6u);
    EXPECT_EQ(problems[0].toString(),
              "1:3: P[9] is not taught (no /POS section and the Position table has 2 rows)");
    EXPECT_EQ(problems[1].toString(), "1:8: J speed must be in %, not mm/sec");
    EXPECT_EQ(problems[2].toString(), "1:17: CNT200 is outside 0..100");
    EXPECT_EQ(problems[3].toString(), "2:1: unknown instruction 'MOVE'");
    EXPECT_EQ(problems[4].toString(), "3:9: unknown label LBL[3]");
    EXPECT_EQ(problems[5].toString(), "4:1: ENDFOR without FOR");
}

} // namespace
} // namespace deltalab::core::tp
