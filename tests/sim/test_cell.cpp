// The work cell (docs/design.md §5.4): the suction gripper picks, carries and releases parts,
// the effector stops at what it touches, the belt carries parts past its photo-eye, and a held
// part loads the arms. Every test runs the model at its 1 kHz step or jumps it (no dynamics).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/sim/robot_model.h>
#include <deltalab/sim/scene_presets.h>

namespace {

using deltalab::core::Position;
using deltalab::core::regs::kStatusCollision;
using deltalab::core::regs::kStatusFault;
using deltalab::sim::CollisionKind;
using deltalab::sim::PartState;
using deltalab::sim::RobotModel;
using deltalab::sim::RobotParameters;

std::uint64_t steps(double seconds) {
    return static_cast<std::uint64_t>(std::llround(seconds * 1000.0));
}

/// The lab robot in a preset scene.
RobotParameters inScene(const std::string& name) {
    RobotParameters p;
    const auto preset = deltalab::sim::scenePreset(name);
    EXPECT_TRUE(preset.has_value()) << name;
    if (preset) {
        p.scene = preset->scene;
        p.objects = preset->parts;
    }
    return p;
}

std::array<double, 3> anglesAt(const RobotModel& model, const Position& where) {
    const deltalab::core::IkResult ik = model.kinematics().inverse(where);
    EXPECT_TRUE(ik.ok()) << where.transpose();
    return {ik.angles[0], ik.angles[1], ik.angles[2]};
}

/// Puts the effector at `where` [mm] at once (no dynamics).
void jump(RobotModel& model, const Position& where) {
    ASSERT_EQ(model.setTarget(anglesAt(model, where)), deltalab::core::regs::RejectReason::None);
    model.jumpToTarget();
    ASSERT_LE((model.position() - where).norm(), 1e-6);
}

/// Moves to `where` [mm] with the dynamics, for at most `seconds`; the lowest z seen [mm].
double moveTo(RobotModel& model, const Position& where, double seconds = 4) {
    model.setTarget(anglesAt(model, where));
    double lowest = model.position().z();
    for (std::uint64_t i = 0; i < steps(seconds) && !model.reached(); ++i) {
        model.step();
        lowest = std::min(lowest, model.position().z());
    }
    return lowest;
}

// The table scene: parts' tops at z = −270 at (40, −30 / 0 / 30), the table top at −290, the
// bin's inside x −70…−20, y −45…45, its floor −290, its rim −275.
const Position kOverPart2(40, 0, -265);

// ---- pick ----

struct PickCase {
    const char* name;
    Position effector; ///< [mm]
    bool picks;
};

class CellPick : public ::testing::TestWithParam<PickCase> {};

TEST_P(CellPick, TheGripperHoldsAPartOnlyWhenTheSensorSeesIt) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, GetParam().effector));
    EXPECT_EQ(model.sensor(), GetParam().picks);
    model.setRobotOutput(1, true);
    model.step();
    EXPECT_EQ(model.cell().held(), GetParam().picks ? 1 : -1);
    EXPECT_EQ(model.cell().payloadKg(), GetParam().picks ? 0.2 : 0.0);
    EXPECT_EQ(model.cell().parts()[1].state,
              GetParam().picks ? PartState::Held : PartState::Waiting);
    EXPECT_EQ(model.sensor(), GetParam().picks); // the vacuum switch while it holds
}

INSTANTIATE_TEST_SUITE_P(
    Reach, CellPick,
    ::testing::Values(PickCase{"FiveMillimetresAbove", Position(40, 0, -265), true},
                      PickCase{"BeyondTheSensorsRange", Position(40, 0, -254), false},
                      PickCase{"OffCentreWithinTheRadius", Position(50, 5, -262), true},
                      PickCase{"BesideThePart", Position(40, 15, -265), false},
                      PickCase{"FarAbove", Position(40, 0, -240), false}),
    [](const ::testing::TestParamInfo<PickCase>& c) { return std::string(c.param.name); });

// ---- carry and release ----

struct ReleaseCase {
    const char* name;
    Position release; ///< where the effector lets go [mm]
    PartState state;
    double topZ; ///< where the part's top ends [mm]
    int placed;
    int dropped;
};

class CellRelease : public ::testing::TestWithParam<ReleaseCase> {};

TEST_P(CellRelease, AReleasedPartFallsStraightDownOntoWhatIsBelowIt) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, kOverPart2 + Position(3, -2, 0)));
    model.setRobotOutput(1, true);
    // Carried with the effector, its offset across the cup kept, its top lifted to the cup.
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(0, 0, -240)));
    EXPECT_LE((model.cell().parts()[1].top - Position(-3, 2, -240)).norm(), 1e-9);
    ASSERT_NO_FATAL_FAILURE(jump(model, GetParam().release));
    model.setRobotOutput(1, false);
    const deltalab::sim::Part& part = model.cell().parts()[1];
    EXPECT_EQ(part.state, GetParam().state);
    EXPECT_NEAR(part.top.x(), GetParam().release.x() - 3, 1e-9);
    EXPECT_NEAR(part.top.y(), GetParam().release.y() + 2, 1e-9);
    EXPECT_NEAR(part.top.z(), GetParam().topZ, 1e-9);
    EXPECT_EQ(model.cell().placed(), GetParam().placed);
    EXPECT_EQ(model.cell().dropped(), GetParam().dropped);
    EXPECT_EQ(model.cell().held(), -1);
    EXPECT_EQ(model.cell().payloadKg(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Where, CellRelease,
    ::testing::Values(
        ReleaseCase{"IntoTheBin", Position(-45, 10, -248), PartState::Placed, -270, 1, 0},
        ReleaseCase{"OntoTheTable", Position(0, -40, -250), PartState::Dropped, -270, 0, 1},
        // Onto part 1 (top −270 at (40, −30)): it rests on it, 20 mm higher.
        ReleaseCase{"OntoAnotherPart", Position(40, -30, -240), PartState::Dropped, -250, 0, 1}),
    [](const ::testing::TestParamInfo<ReleaseCase>& c) { return std::string(c.param.name); });

TEST(Cell, APartReleasedBesideTheTableFallsToTheFloor) {
    RobotParameters p = inScene("table");
    p.scene.table.xMinMm = 20; // the table ends at x = 20
    RobotModel model(p);
    ASSERT_NO_FATAL_FAILURE(jump(model, kOverPart2));
    model.setRobotOutput(1, true);
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(0, -40, -250)));
    model.setRobotOutput(1, false);
    EXPECT_EQ(model.cell().parts()[1].state, PartState::OnFloor);
    EXPECT_NEAR(model.cell().parts()[1].top.z(), p.scene.floorZMm + 20, 1e-9);
    EXPECT_EQ(model.cell().dropped(), 1);
    EXPECT_EQ(model.cell().placed(), 0);
}

TEST(Cell, ASceneResetPutsEveryPartBack) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, kOverPart2));
    model.setRobotOutput(1, true);
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(-45, 0, -248)));
    model.setRobotOutput(1, false);
    ASSERT_EQ(model.cell().placed(), 1);
    model.resetScene();
    EXPECT_EQ(model.cell().placed(), 0);
    EXPECT_EQ(model.cell().parts()[1].state, PartState::Waiting);
    EXPECT_LE((model.cell().parts()[1].top - Position(40, 0, -270)).norm(), 1e-12);
}

// ---- collisions ----

TEST(Cell, TheEffectorStopsAtTheTableWithAFaultAndNeverPassesThrough) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(0, 0, -250)));
    // A target 10 mm inside the table.
    const double lowest = moveTo(model, Position(0, 0, -300));
    EXPECT_GE(lowest, -290.0);
    EXPECT_LT(lowest, -289.0); // it did get there
    EXPECT_TRUE(model.collided());
    EXPECT_FALSE(model.reached());
    EXPECT_EQ(model.statusBits() & (kStatusCollision | kStatusFault),
              kStatusCollision | kStatusFault);
    EXPECT_EQ(model.cell().collisions(), 1);
    const deltalab::sim::Contact& hit = model.cell().lastCollision();
    EXPECT_EQ(hit.kind, CollisionKind::Table);
    EXPECT_FALSE(hit.byPart);
    EXPECT_EQ(hit.describe(model.cell().scene()), "effector hit the table at z = -290.0 mm");
    // It stays stopped there, and a target away from the table ends the stop.
    model.run(500);
    EXPECT_GE(model.position().z(), -290.0);
    EXPECT_EQ(model.cell().collisions(), 1);
    moveTo(model, Position(0, 0, -250));
    EXPECT_TRUE(model.reached());
    EXPECT_FALSE(model.collided());
    EXPECT_EQ(model.statusBits() & (kStatusCollision | kStatusFault), 0);
    // Another push into the table is another collision.
    moveTo(model, Position(10, 0, -295));
    EXPECT_EQ(model.cell().collisions(), 2);
    model.resetScene();
    EXPECT_EQ(model.cell().collisions(), 0);
    EXPECT_FALSE(model.collided());
}

TEST(Cell, AHeldPartDrivenIntoABinWallStopsTheRobot) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, kOverPart2));
    model.setRobotOutput(1, true);
    model.step();
    ASSERT_EQ(model.cell().held(), 1);
    // At z = −265 the part's bottom (−285) is below the rim (−275): sideways, 1 mm at a time,
    // into the wall at x = −17…−20.
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(10, 0, -265)));
    for (double x = 9; x >= -45 && !model.collided(); x -= 1) {
        moveTo(model, Position(x, 0, -265));
    }
    ASSERT_TRUE(model.collided());
    const deltalab::sim::Contact& hit = model.cell().lastCollision();
    EXPECT_EQ(hit.kind, CollisionKind::BinWall);
    EXPECT_TRUE(hit.byPart);
    EXPECT_EQ(hit.describe(model.cell().scene()),
              "held part hit the wall of bin 'bin' at z = -285.0 mm");
    // The part's edge (radius 12) stopped at the wall's outside (x = −17).
    EXPECT_GE(model.position().x() - 12, -17.0 - 1e-9);
    EXPECT_LT(model.position().x() - 12, -16.5);
}

TEST(Cell, WithoutDynamicsATargetInsideTheTableIsNotTaken) {
    RobotModel model(inScene("table"));
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(0, 0, -250)));
    model.setTarget(anglesAt(model, Position(0, 0, -300)));
    model.jumpToTarget();
    EXPECT_TRUE(model.collided());
    EXPECT_LE((model.position() - Position(0, 0, -250)).norm(), 1e-6);
    EXPECT_EQ(model.cell().collisions(), 1);
}

TEST(Cell, TodaysDefaultRobotHasNothingToHitInItsWorkspace) {
    RobotModel model; // no table, the floor below the workspace (z ≥ −321)
    moveTo(model, Position(0, 0, -320), 6);
    EXPECT_TRUE(model.reached());
    EXPECT_FALSE(model.collided());
}

// ---- the belt ----

TEST(Cell, TheBeltCarriesPartsPastThePhotoEyeAndOffItsEnd) {
    RobotModel model(inScene("conveyor"));
    // 40 mm/s from x = −150; the photo-eye at 180 mm (x = 30) sees a part of radius 12 from
    // 168 to 192 mm: 4.2 s to 4.8 s; a part every 6 s of running; 300 mm to the end: 7.5 s.
    ASSERT_EQ(model.cell().parts().size(), 5u);
    EXPECT_EQ(model.cell().parts()[0].state, PartState::Absent);
    model.run(100); // the belt is off: nothing arrives
    EXPECT_EQ(model.cell().parts()[0].state, PartState::Absent);
    model.setDigitalOutput(1, true);
    model.run(steps(4.19));
    EXPECT_EQ(model.cell().parts()[0].state, PartState::OnBelt);
    EXPECT_NEAR(model.cell().parts()[0].top.x(), -150 + 0.04 * 4190, 1e-6);
    EXPECT_NEAR(model.cell().parts()[0].top.z(), -270, 1e-12);
    EXPECT_FALSE(model.digitalInput(1));
    model.run(steps(0.02));
    EXPECT_TRUE(model.digitalInput(1));
    // The belt stopped, the part stays in the beam.
    model.setDigitalOutput(1, false);
    model.run(steps(10));
    EXPECT_TRUE(model.digitalInput(1));
    EXPECT_EQ(model.cell().parts()[1].state, PartState::Absent);
    model.setDigitalOutput(1, true);
    model.run(steps(0.58)); // 4.79 s of running
    EXPECT_TRUE(model.digitalInput(1));
    model.run(steps(0.02));
    EXPECT_FALSE(model.digitalInput(1));
    model.run(steps(1.2)); // 6.01 s: the second part has arrived
    EXPECT_EQ(model.cell().parts()[1].state, PartState::OnBelt);
    EXPECT_EQ(model.cell().missed(), 0);
    model.run(steps(1.5)); // 7.51 s: the first one fell off the end
    EXPECT_EQ(model.cell().parts()[0].state, PartState::Missed);
    EXPECT_EQ(model.cell().missed(), 1);
    EXPECT_NEAR(model.cell().parts()[0].top.z(), model.parameters().scene.floorZMm + 20, 1e-12);
}

TEST(Cell, APartPickedFromTheStoppedBeltIsPlacedInTheBin) {
    RobotModel model(inScene("conveyor"));
    model.setDigitalOutput(1, true);
    model.run(steps(4.5)); // part 1 at s = 180 mm: x = 30, y = 30
    model.setDigitalOutput(1, false);
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(30, 30, -265)));
    model.setRobotOutput(1, true);
    ASSERT_EQ(model.cell().held(), 0);
    EXPECT_FALSE(model.digitalInput(1)); // no part in the beam now
    ASSERT_NO_FATAL_FAILURE(jump(model, Position(-45, -30, -248)));
    model.setRobotOutput(1, false);
    EXPECT_EQ(model.cell().parts()[0].state, PartState::Placed);
    EXPECT_EQ(model.cell().placed(), 1);
}

// ---- payload ----

TEST(Cell, AHeldPartChangesTheStepResponse) {
    // A part in the air where the robot can reach it (no table), picked at rest.
    RobotParameters p;
    deltalab::sim::TableObject part;
    part.name = "weight";
    part.x = 0;
    part.y = 0;
    part.z = -255;
    part.massKg = 0.5;
    p.objects = {part};
    RobotModel empty(p);
    RobotModel loaded(p);
    for (RobotModel* m : {&empty, &loaded}) {
        ASSERT_NO_FATAL_FAILURE(jump(*m, Position(0, 0, -250)));
    }
    loaded.setRobotOutput(1, true);
    ASSERT_EQ(loaded.cell().payloadKg(), 0.5);
    const std::array<double, 3> target = anglesAt(empty, Position(30, 20, -200));
    empty.setTarget(target);
    loaded.setTarget(target);
    double angleGap = 0;
    double currentGap = 0;
    for (int i = 0; i < 1000; ++i) {
        empty.step();
        loaded.step();
        for (int k = 0; k < 3; ++k) {
            angleGap = std::max(
                angleGap, std::abs(loaded.joint(k).trueAngleDeg - empty.joint(k).trueAngleDeg));
            currentGap =
                std::max(currentGap, std::abs(loaded.joint(k).current - empty.joint(k).current));
        }
    }
    // The drive does not know the payload: the PID has to carry it. The loaded arms follow
    // another trajectory (≈ 0.01° apart with the default stiff loop), and hold the pose with
    // ≈ 12 % more current: the platform's 2.5 kg share (platform and forearm wrist halves)
    // becomes 3 kg.
    EXPECT_GT(angleGap, 0.005);
    EXPECT_GT(currentGap, 0.02);
    for (int k = 0; k < 3; ++k) {
        EXPECT_GT(std::abs(loaded.joint(k).current), 1.08 * std::abs(empty.joint(k).current))
            << "joint " << k + 1;
    }
    // Both get there.
    for (RobotModel* m : {&empty, &loaded}) {
        m->run(steps(3));
        EXPECT_TRUE(m->reached());
    }
    EXPECT_EQ(loaded.cell().held(), 0);
}

} // namespace
