#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {
namespace {

const char* const kThesisExample =
    "1: LBL[1:Begining]; (Label to jump to)\n"
    "2: UFRAME_NUM= 1; (Frame number similar to work coordinates)\n"
    "3: UTOOL_NUM= 1; (calls Tool number offset)\n"
    "4: J P[1:Perch] 50% CNT100 ; (jog to a recorded position at 50%) (CNT=round off going to "
    "point)\n"
    "5: RO[1] = ON; (turns on an output RO 1)\n"
    "6: RO[2] = OFF; (turns off an output RO 2)\n"
    "7: RO[3] = ON; (turns on an output RO 3)\n"
    "8: L P[2] 100mm/sec FINE ; (linear move to a recorded position)\n"
    "9: JMP LBL[1] ;\n";

std::string readProgram(const std::string& name) {
    // The shipped examples, resources/programs/, from the core test data folder.
    std::ifstream in(std::string(DELTALAB_TEST_DATA_DIR) + "/../../../resources/programs/" + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(TpParser, ThesisExampleParsesWithNumbersNotesAndValues) {
    const ParseResult r = TpParser::parse(kThesisExample);
    ASSERT_TRUE(r.ok()) << r.problems.front().toString();
    ASSERT_EQ(r.program.lines.size(), 9u);
    const ProgramLine& l1 = r.program.lines[0];
    EXPECT_EQ(l1.number, 1);
    ASSERT_EQ(l1.statement.kind(), StatementKind::Label);
    EXPECT_EQ(l1.statement.get<ins::Label>().index, 1);
    EXPECT_EQ(l1.statement.get<ins::Label>().name, "Begining");
    ASSERT_EQ(l1.notes.size(), 1u);
    EXPECT_EQ(l1.notes[0], "Label to jump to");
    ASSERT_EQ(r.program.lines[1].statement.kind(), StatementKind::UFrame);
    EXPECT_EQ(r.program.lines[1].statement.get<ins::UFrame>().index, 1);
    const ProgramLine& l4 = r.program.lines[3];
    ASSERT_EQ(l4.statement.kind(), StatementKind::Motion);
    const MotionStatement& j = l4.statement.get<ins::Motion>();
    EXPECT_EQ(j.type, MotionType::Joint);
    EXPECT_EQ(j.target.index, 1);
    EXPECT_EQ(j.target.name, "Perch");
    EXPECT_EQ(j.speed, 50.0);
    EXPECT_EQ(j.unit, SpeedUnit::Percent);
    EXPECT_FALSE(j.fine);
    EXPECT_EQ(j.cnt, 100);
    ASSERT_EQ(l4.notes.size(), 2u);
    EXPECT_EQ(l4.notes[1], "CNT=round off going to point");
    EXPECT_EQ(r.program.lines[4].statement.kind(), StatementKind::Output);
    ASSERT_TRUE(r.program.lines[5].statement.is<ins::Output>());
    EXPECT_EQ(r.program.lines[5].statement.get<ins::Output>().value, OutputValue::Off);
    ASSERT_TRUE(r.program.lines[7].statement.is<ins::Motion>());
    const MotionStatement& l = r.program.lines[7].statement.get<ins::Motion>();
    EXPECT_EQ(l.type, MotionType::Linear);
    EXPECT_EQ(l.unit, SpeedUnit::MmPerSec);
    EXPECT_EQ(l.speed, 100.0);
    EXPECT_TRUE(l.fine);
    EXPECT_EQ(r.program.lines[8].statement.kind(), StatementKind::Jump);
    // Positions are 1-based line and column in the file.
    EXPECT_EQ(r.program.lines[7].statement.pos.line, 8u);
    EXPECT_EQ(r.program.lines[7].statement.pos.column, 4u);
    EXPECT_EQ(r.program.lines[7].statement.get<ins::Motion>().speedPos.column, 11u);
}

TEST(TpParser, FullLsFileReadsHeaderBodyAndJointAndCartesianPositions) {
    const ParseResult r = TpParser::parse("/PROG  DEMO\n"
                                          "/ATTR\n"
                                          "COMMENT = \"demo\";\n"
                                          "/MN\n"
                                          "   1:  J P[1] 100% FINE ;\n"
                                          "   2:  L P[2:Over] 250mm/sec CNT50 ;\n"
                                          "/POS\n"
                                          "P[1]{\n"
                                          "   GP1:\n"
                                          "\tUF : 0, UT : 1,\n"
                                          "\tJ1 = 10.500 deg,\tJ2 = -5.000 deg,\tJ3 = 20.000 deg\n"
                                          "};\n"
                                          "P[2:\"Over\"]{\n"
                                          "   GP1:\n"
                                          "\tUF : 0, UT : 0,\t\tCONFIG : 'N U T, 0, 0, 0',\n"
                                          "\tX = 10.000 mm,\tY = -20.000 mm,\tZ = -250.000 mm,\n"
                                          "\tW = 0.000 deg,\tP = 0.000 deg,\tR = 0.000 deg\n"
                                          "};\n"
                                          "/END\n");
    ASSERT_TRUE(r.ok()) << r.problems.front().toString();
    EXPECT_TRUE(r.program.lsFile);
    EXPECT_EQ(r.program.name, "DEMO");
    ASSERT_EQ(r.program.headerLines.size(), 2u);
    EXPECT_EQ(r.program.headerLines[1], "COMMENT = \"demo\";");
    ASSERT_EQ(r.program.lines.size(), 2u);
    EXPECT_EQ(r.program.lines[1].sourceLine, 6u);
    ASSERT_EQ(r.program.positions.size(), 2u);
    const PositionEntry* p1 = r.program.position(1);
    ASSERT_NE(p1, nullptr);
    EXPECT_TRUE(p1->joint);
    EXPECT_EQ(p1->userTool, 1);
    EXPECT_EQ(p1->values, Eigen::Vector3d(10.5, -5, 20));
    const PositionEntry* p2 = r.program.position(2);
    ASSERT_NE(p2, nullptr);
    EXPECT_FALSE(p2->joint);
    EXPECT_EQ(p2->name, "Over");
    EXPECT_EQ(p2->config, "N U T, 0, 0, 0");
    EXPECT_EQ(p2->values, Eigen::Vector3d(10, -20, -250));
    EXPECT_EQ(p2->pos.line, 13u);
}

TEST(TpParser, ExpressionsFollowPrecedenceAndKeepParentheses) {
    const ParseResult r = TpParser::parse("R[1]=2+3*R[2] MOD 4 ;\n"
                                          "IF (R[1]>3 AND DI[2]=ON) OR RI[1]=OFF,CALL SUB ;\n");
    ASSERT_TRUE(r.ok()) << r.problems.front().toString();
    ASSERT_TRUE(r.program.lines[0].statement.is<ins::RegisterAssign>());
    const Expr& e = r.program.lines[0].statement.get<ins::RegisterAssign>().value;
    ASSERT_EQ(e.kind, ExprKind::Binary);
    EXPECT_EQ(e.op, BinaryOp::Add);
    EXPECT_EQ(e.operands[1].op, BinaryOp::Mod);
    EXPECT_EQ(e.operands[1].operands[0].op, BinaryOp::Mul);
    ASSERT_EQ(r.program.lines[1].statement.kind(), StatementKind::If);
    const ins::If& s = r.program.lines[1].statement.get<ins::If>();
    EXPECT_EQ(s.condition.op, BinaryOp::Or);
    EXPECT_EQ(s.condition.operands[0].kind, ExprKind::Paren);
    EXPECT_TRUE(s.branch.call);
    EXPECT_EQ(s.branch.program, "SUB");
}

/// Valid statements: source → canonical text.
struct Canonical {
    const char* source;
    const char* printed;
};

class TpParserCanonical : public ::testing::TestWithParam<Canonical> {};

TEST_P(TpParserCanonical, PrintsCanonicalTextThatParsesBackTheSame) {
    const ParseResult r = TpParser::parse(GetParam().source);
    ASSERT_TRUE(r.ok()) << r.problems.front().toString();
    ASSERT_EQ(r.program.lines.size(), 1u);
    EXPECT_EQ(TpPrinter::statement(r.program.lines[0].statement), GetParam().printed);
    const ParseResult again = TpParser::parse(TpPrinter::print(r.program));
    ASSERT_TRUE(again.ok()) << again.problems.front().toString();
    EXPECT_EQ(TpPrinter::print(again.program), TpPrinter::print(r.program));
}

INSTANTIATE_TEST_SUITE_P(
    Statements, TpParserCanonical,
    ::testing::Values(
        Canonical{"! pick the part ;", "!pick the part"},
        Canonical{"//J P[1] 50% FINE ;", "//J P[1] 50% FINE"},
        Canonical{"LBL[3:Loop top] ;", "LBL[3:Loop top]"}, Canonical{"jmp lbl[3] ;", "JMP LBL[3]"},
        Canonical{"CALL GRIP ;", "CALL GRIP"}, Canonical{"END ;", "END"},
        Canonical{"ABORT ;", "ABORT"}, Canonical{"PAUSE ;", "PAUSE"},
        Canonical{"MESSAGE[Part missing, check feeder] ;", "MESSAGE[Part missing, check feeder]"},
        Canonical{"J P[1] 50% FINE ;", "J P[1] 50% FINE"},
        Canonical{"L P[2] 100mm/sec CNT50 ;", "L P[2] 100mm/sec CNT50"},
        Canonical{"L P[2] 600cm/min CNT 20 ;", "L P[2] 600cm/min CNT20"},
        Canonical{"L PR[3] 12.5mm/sec FINE Offset,PR[2] ;", "L PR[3] 12.5mm/sec FINE Offset,PR[2]"},
        Canonical{"UFRAME_NUM = 0 ;", "UFRAME_NUM=0"}, Canonical{"UTOOL_NUM=2 ;", "UTOOL_NUM=2"},
        Canonical{"OVERRIDE = 30% ;", "OVERRIDE=30%"}, Canonical{"RO[1] = ON ;", "RO[1]=ON"},
        Canonical{"DO[4]=PULSE,0.5sec ;", "DO[4]=PULSE,0.5sec"},
        Canonical{"DO[4]=PULSE ;", "DO[4]=PULSE"},
        Canonical{"R[1:count] = R[1] + 1 ;", "R[1:count]=R[1]+1"},
        Canonical{"R[2]=(R[1]-3) DIV 2 ;", "R[2]=(R[1]-3) DIV 2"},
        Canonical{"R[3]=-R[1]*PR[1,3]/4 ;", "R[3]=-R[1]*PR[1,3]/4"},
        Canonical{"R[4]=RI[1]+DO[2] ;", "R[4]=RI[1]+DO[2]"},
        Canonical{"PR[1]=LPOS ;", "PR[1]=LPOS"}, Canonical{"PR[2]=JPOS ;", "PR[2]=JPOS"},
        Canonical{"PR[3]=P[4] ;", "PR[3]=P[4]"}, Canonical{"PR[3]=PR[1] ;", "PR[3]=PR[1]"},
        Canonical{"PR[1,3]=PR[1,3]-20 ;", "PR[1,3]=PR[1,3]-20"},
        Canonical{"IF R[1]>=3,JMP LBL[2] ;", "IF R[1]>=3,JMP LBL[2]"},
        Canonical{"IF (DI[1] AND !F[2]),F[1]=(ON) ;", "IF (DI[1] AND !F[2]),F[1]=(ON)"},
        Canonical{"IF (F[1]),R[100:n]=(R[100:n]+1) ;", "IF (F[1]),R[100:n]=(R[100:n]+1)"},
        Canonical{"if r[1]=2 then ;", "IF R[1]=2 THEN"},
        Canonical{"CALL PICK(1,R[2],AR[3]) ;", "CALL PICK(1,R[2],AR[3])"},
        Canonical{"L P[1] R[5:v]mm/sec CNT10 Tool_Offset,PR[2] Skip,LBL[3] ACC80 PTH ;",
                  "L P[1] R[5:v]mm/sec CNT10 Tool_Offset,PR[2] Skip,LBL[3] ACC80 PTH"},
        Canonical{"L P[1] 100mm/sec FINE TB .10sec,P-SPS ;",
                  "L P[1] 100mm/sec FINE TB .10sec,P-SPS"},
        Canonical{"GO[1]=R[2]+1 ;", "GO[1]=R[2]+1"},
        Canonical{"TIMER[2]=reset ;", "TIMER[2]=RESET"},
        Canonical{"SKIP CONDITION RI[1]=ON ;", "SKIP CONDITION RI[1]=ON"},
        Canonical{"IF (RI[1]=ON AND R[2]<>0),CALL GRIP ;", "IF (RI[1]=ON AND R[2]<>0),CALL GRIP"},
        Canonical{"SELECT R[1]=1,JMP LBL[1] ;", "SELECT R[1]=1,JMP LBL[1]"},
        Canonical{"       =2,CALL PLACE ;", "=2,CALL PLACE"},
        Canonical{"ELSE,JMP LBL[9] ;", "ELSE,JMP LBL[9]"},
        Canonical{"FOR R[1]=1 TO 10 ;", "FOR R[1]=1 TO 10"},
        Canonical{"FOR R[1]=R[2] DOWNTO 0 ;", "FOR R[1]=R[2] DOWNTO 0"},
        Canonical{"ENDFOR ;", "ENDFOR"}, Canonical{"WAIT 1.5(sec) ;", "WAIT 1.5(sec)"},
        Canonical{"WAIT .25sec ;", "WAIT 0.25(sec)"}, Canonical{"WAIT RI[1]=ON ;", "WAIT RI[1]=ON"},
        Canonical{"WAIT DI[2]=OFF TIMEOUT, LBL[5] ;", "WAIT DI[2]=OFF TIMEOUT,LBL[5]"}));

TEST(TpParser, PositionNameWithAQuoteRoundTrips) {
    // Found by fuzz/fuzz_tp_program: a /POS name read raw (an unclosed quote) was printed in
    // quotes, and the printed program no longer parsed.
    const std::string text = "/PROG X\n/MN\n 1: J P[1] 10% FINE ;\n/POS\nP[1:\"Corner ]{\n"
                             " GP1:\n UF : 0, UT : 0,\n J1 = 1 deg, J2 = 2 deg, J3 = 3 deg\n};\n"
                             "/END\n";
    const ParseResult first = TpParser::parse(text);
    ASSERT_TRUE(first.ok()) << first.problems.front().toString();
    ASSERT_EQ(first.program.positions.size(), 1u);
    const std::string printed = TpPrinter::print(first.program);
    const ParseResult second = TpParser::parse(printed);
    ASSERT_TRUE(second.ok()) << second.problems.front().toString() << "\n" << printed;
    EXPECT_EQ(second.program.positions[0].name, first.program.positions[0].name);
    EXPECT_EQ(TpPrinter::print(second.program), printed);
}

TEST(TpParser, RoundTripOfTheShippedExamplesIsStable) {
    for (const char* name :
         {"thesis_example.ls", "square.ls", "pick_and_place.ls", "counter_loop.ls"}) {
        SCOPED_TRACE(name);
        const std::string text = readProgram(name);
        ASSERT_FALSE(text.empty());
        const ParseResult first = TpParser::parse(text);
        ASSERT_TRUE(first.ok()) << first.problems.front().toString();
        const std::string printed = TpPrinter::print(first.program);
        const ParseResult second = TpParser::parse(printed);
        ASSERT_TRUE(second.ok()) << second.problems.front().toString();
        EXPECT_EQ(TpPrinter::print(second.program), printed);
        ASSERT_EQ(second.program.lines.size(), first.program.lines.size());
        ASSERT_EQ(second.program.positions.size(), first.program.positions.size());
        for (std::size_t i = 0; i < first.program.lines.size(); ++i) {
            EXPECT_EQ(second.program.lines[i].statement.kind(),
                      first.program.lines[i].statement.kind());
            EXPECT_EQ(second.program.lines[i].number, first.program.lines[i].number);
            EXPECT_EQ(second.program.lines[i].notes, first.program.lines[i].notes);
        }
        for (std::size_t i = 0; i < first.program.positions.size(); ++i) {
            EXPECT_EQ(second.program.positions[i].values, first.program.positions[i].values);
            EXPECT_EQ(second.program.positions[i].joint, first.program.positions[i].joint);
        }
    }
}

/// Broken programs: the first problem's line, column and message.
struct Broken {
    const char* name;
    const char* source;
    std::size_t line;
    std::size_t column;
    const char* message;
};

void PrintTo(const Broken& b, std::ostream* os) {
    *os << b.name;
}

class TpParserBroken : public ::testing::TestWithParam<Broken> {};

TEST_P(TpParserBroken, ReportsLineColumnAndMessage) {
    const Broken& b = GetParam();
    const ParseResult r = TpParser::parse(b.source);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.problems[0].pos.line, b.line);
    EXPECT_EQ(r.problems[0].pos.column, b.column);
    EXPECT_EQ(r.problems[0].message, b.message);
}

INSTANTIATE_TEST_SUITE_P(
    Programs, TpParserBroken,
    ::testing::Values(
        Broken{"MissingSemicolon", "1: J P[1] 50% FINE\n", 1, 19,
               "expected ';', found end of line"},
        Broken{"MissingUnit", "J P[1] 50 FINE ;\n", 1, 11,
               "expected a speed unit (%, mm/sec or cm/min), found 'FINE'"},
        Broken{"UnknownInstruction", "LBL[1] ;\nMOVE P[1] ;\n", 2, 1, "unknown instruction 'MOVE'"},
        Broken{"MissingTermination", "L P[2] 100mm/sec ;\n", 1, 18,
               "expected FINE or CNTn, found ';'"},
        Broken{"BadCnt", "L P[2] 100mm/sec CNTX ;\n", 1, 18,
               "expected CNT followed by 0..100, found 'CNTX'"},
        Broken{"JumpWithoutLabel", "\n\nJMP 3 ;\n", 3, 5, "expected LBL, found '3'"},
        Broken{"FractionalIndex", "R[1.5]=2 ;\n", 1, 3,
               "an index must be a whole number, found '1.5'"},
        Broken{"AssignInput", "RI[1]=ON ;\n", 1, 1, "RI is an input: it cannot be assigned"},
        Broken{"OutputValue", "RO[1]=1 ;\n", 1, 7, "expected ON, OFF or PULSE, found '1'"},
        Broken{"TextAfterSemicolon", "END ; extra\n", 1, 7,
               "only (notes) may follow the ';', found 'extra'"},
        Broken{"UnclosedNote", "END ; (open\n", 1, 7, "unclosed '(' in a note"},
        Broken{"UnclosedParen", "R[1]=(1+2 ;\n", 1, 11, "expected ')', found ';'"},
        Broken{"PrWithoutElement", "R[1]=PR[2] ;\n", 1, 6,
               "PR[2] in an expression needs an element: PR[i,j]"},
        Broken{"WaitWithoutSec", "WAIT 2 ;\n", 1, 8, "expected SEC, found ';'"},
        Broken{"ForWithoutTo", "FOR R[1]=1 10 ;\n", 1, 12, "expected TO or DOWNTO, found '10'"},
        Broken{"IfWithoutBranch", "IF R[1]=1,LBL[3] ;\n", 1, 11,
               "expected JMP LBL[n] or CALL program, found 'LBL'"},
        Broken{"BadCharacter", "R[1]=2 # 3 ;\n", 1, 8, "unexpected character '#'"},
        Broken{"LsWithoutMn", "/PROG X\n/ATTR\n/END\n", 1, 1, "missing /MN section"},
        Broken{"PosWithoutAxes",
               "/PROG X\n/MN\n 1: J P[1] 10% FINE ;\n/POS\nP[1]{\n GP1:\n UF : 0, UT : 0\n};\n"
               "/END\n",
               5, 1, "P[1] needs J1, J2, J3 or X, Y, Z (not both)"},
        Broken{"TextAfterEnd", "/PROG X\n/MN\n/POS\n/END\nEND ;\n", 5, 1, "text after /END"},
        // Found by fuzz/fuzz_tp_program: a line number beyond int was undefined behaviour.
        Broken{"HugeLineNumber", "777777777777777777777777777777777777777: END ;\n", 1, 1,
               "line number 777777777777777777777777777777777777777 is larger than 99999"}));

TEST(TpParser, EveryBrokenLineIsReportedAndTheRestStillParses) {
    const ParseResult r = TpParser::parse("J P[1] 50 FINE ;\nRO[1]=ON ;\nMOVE ;\n");
    ASSERT_EQ(r.problems.size(), 2u);
    EXPECT_EQ(r.problems[0].pos.line, 1u);
    EXPECT_EQ(r.problems[1].pos.line, 3u);
    ASSERT_EQ(r.program.lines.size(), 3u);
    EXPECT_EQ(r.program.lines[0].statement.kind(), StatementKind::Invalid);
    EXPECT_EQ(r.program.lines[1].statement.kind(), StatementKind::Output);
}

TEST(TpParser, CrlfBomAndBlankLinesKeepFileLineNumbers) {
    const ParseResult r = TpParser::parse("\xEF\xBB\xBFLBL[1] ;\r\n\r\n  JMP LBL[1] ;\r\n");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.program.lines.size(), 3u);
    EXPECT_EQ(r.program.lines[1].statement.kind(), StatementKind::Empty);
    EXPECT_EQ(r.program.lines[2].statement.pos.line, 3u);
    EXPECT_EQ(r.program.lines[2].statement.pos.column, 3u);
}

TEST(TpPrinter, NumbersAreShortestExact) {
    EXPECT_EQ(TpPrinter::number(0.5), "0.5");
    EXPECT_EQ(TpPrinter::number(100), "100");
    EXPECT_EQ(TpPrinter::number(-12.25), "-12.25");
    EXPECT_EQ(TpPrinter::number(0.1), "0.1");
}

} // namespace
} // namespace deltalab::core::tp
