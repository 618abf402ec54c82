// The corpus of programs written in the style of real FANUC exports (tests/core/data/tp_corpus:
// /ATTR and /APPL headers, numbered and blank lines, CRLF, point logic, each supported feature
// and each refused one): every file is accepted, or refused with exactly the expected messages
// (one per refused feature), as `deltactl check --lenient-calls` reports them.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>

namespace deltalab::core::tp {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(DELTALAB_TEST_DATA_DIR) / "tp_corpus";

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// expected.txt: file → its expected messages ("ok" → none).
std::map<std::string, std::vector<std::string>> expectations() {
    std::map<std::string, std::vector<std::string>> out;
    std::istringstream in(readText(kCorpus / "expected.txt"));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        const std::size_t tab = line.find('\t');
        std::vector<std::string>& messages = out[line.substr(0, tab)];
        if (line.substr(tab + 1) != "ok") {
            messages.push_back(line.substr(tab + 1));
        }
    }
    return out;
}

std::vector<std::string> corpusFiles() {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
        if (entry.path().extension() == ".ls") {
            files.push_back(entry.path().filename().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

class TpCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(TpCorpus, IsAcceptedOrRefusedWithExactlyTheExpectedMessages) {
    const std::string& file = GetParam();
    const auto all = expectations();
    const auto expected = all.find(file);
    ASSERT_NE(expected, all.end()) << file << " has no line in expected.txt";
    const ParseResult parsed = TpParser::parse(readText(kCorpus / file));
    CheckOptions options;
    options.lenientCalls = true;
    std::vector<std::string> messages;
    for (const Problem& p : TpChecker::check(parsed, options)) {
        messages.push_back(p.toString());
    }
    EXPECT_EQ(messages, expected->second);
    if (messages.empty()) {
        // What is accepted prints as canonical text that reads back the same.
        const std::string printed = TpPrinter::print(parsed.program);
        const ParseResult again = TpParser::parse(printed);
        ASSERT_TRUE(again.ok()) << again.problems.front().toString() << "\n" << printed;
        EXPECT_EQ(TpPrinter::print(again.program), printed);
    }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, TpCorpus, ::testing::ValuesIn(corpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param.substr(0, param.param.size() - 3);
                         });

TEST(TpCorpus, HoldsAtLeastFortyFixturesOfBothOutcomes) {
    const auto all = expectations();
    EXPECT_EQ(all.size(), corpusFiles().size());
    EXPECT_GE(all.size(), 40u);
    const auto refused = std::count_if(all.begin(), all.end(), [](const auto& e) {
        return !e.second.empty() &&
               e.second.front().find("is not supported by DeltaLab") != std::string::npos;
    });
    EXPECT_GE(refused, 20);
    EXPECT_GE(all.size() - static_cast<std::size_t>(refused), 20u);
}

TEST(TpCorpus, IgnoredOptionsAreNotesOncePerOption) {
    const ParseResult parsed = TpParser::parse(readText(kCorpus / "load_options.ls"));
    ASSERT_EQ(parsed.notes.size(), 3u);
    EXPECT_EQ(parsed.notes[0].toString(),
              "23:30: note: RT_LD10 is ignored: DeltaLab's path planner has no such option (the "
              "robot goes to the same place)");
    EXPECT_EQ(parsed.notes[2].feature, "PTH");
    EXPECT_TRUE(TpChecker::check(parsed).empty());
}

} // namespace
} // namespace deltalab::core::tp
