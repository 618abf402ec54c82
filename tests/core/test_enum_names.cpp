// The enums' names are tables (enum_names.h), so the compiler no longer names a value a table
// lacks: these tests do, for every value of every named enum, and check the names differ.

#include <set>
#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/enum_names.h>
#include <deltalab/core/kinematics_types.h>
#include <deltalab/core/program_robot_port.h>
#include <deltalab/core/program_runner.h>
#include <deltalab/core/replay_engine.h>
#include <deltalab/core/tp_syntax.h>

namespace deltalab::core {
namespace {

/// Every value from the first to `last` has its own name, none of them "?".
template <typename E>
void expectEveryValueNamed(E last) {
    std::set<std::string> seen;
    for (int i = 0; i <= static_cast<int>(last); ++i) {
        const std::string name = toString(static_cast<E>(i));
        EXPECT_NE(name, "?") << "value " << i;
        EXPECT_TRUE(seen.insert(name).second) << "value " << i << " repeats \"" << name << "\"";
    }
}

TEST(EnumNames, NameOfFindsTheRowAndFallsBackToUnknown) {
    enum class Colour { Red, Green, Blue };
    static constexpr EnumName<Colour> kNames[] = {{Colour::Red, "red"}, {Colour::Green, "green"}};
    EXPECT_STREQ(nameOf(Colour::Green, kNames), "green");
    EXPECT_STREQ(nameOf(Colour::Blue, kNames), "?");
    EXPECT_STREQ(nameOf(Colour::Blue, kNames, "none"), "none");
}

TEST(EnumNames, EveryCoreEnumValueHasItsOwnName) {
    expectEveryValueNamed(KinematicsStatus::AboveBase);
    expectEveryValueNamed(IoSignal::DO);
    expectEveryValueNamed(tp::RunState::Failed);
    expectEveryValueNamed(ReplayState::Failed);
    expectEveryValueNamed(ReplayResult::Busy);
    expectEveryValueNamed(tp::RefKind::TIMER);
    expectEveryValueNamed(tp::BinaryOp::Or);
    expectEveryValueNamed(tp::SpeedUnit::CmPerMin);
}

} // namespace
} // namespace deltalab::core
