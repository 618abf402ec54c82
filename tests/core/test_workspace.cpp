#include <cmath>

#include <gtest/gtest.h>

#include <deltalab/core/workspace.h>

#include "robots.h"

namespace deltalab::core {
namespace {

TEST(Workspace, ZRangeSpansTheJointLimitExtremes) {
    const DeltaKinematics kin;
    const WorkspaceSample w = sampleWorkspace(kin, {4.0, 60});
    ASSERT_TRUE(w.ok);
    // The highest pose has every arm at its upper stop (−20°), the lowest at its lower (89°).
    EXPECT_NEAR(w.zMaxMm, kin.forward({-20, -20, -20}).position.z(), 1e-9);
    EXPECT_NEAR(w.zMinMm, kin.forward({89, 89, 89}).position.z(), 1e-9);
    EXPECT_LT(w.zMaxMm, 0.0);
}

TEST(Workspace, VolumeConvergesAsCellsShrinkAndMatchesTheSlices) {
    const DeltaKinematics kin;
    const WorkspaceSample coarse = sampleWorkspace(kin, {6.0, 40});
    const WorkspaceSample fine = sampleWorkspace(kin, {3.0, 40});
    ASSERT_TRUE(coarse.ok && fine.ok);
    EXPECT_NEAR(coarse.volumeMm3 / fine.volumeMm3, 1.0, 0.05);
    // Volume as the integral of slice areas over z, an independent path through the same IK.
    double integral = 0;
    const double dz = 3.0;
    for (double z = fine.zMinMm - dz; z < fine.zMaxMm + dz; z += dz) {
        integral += sliceWorkspace(kin, z, 3.0).areaMm2 * dz;
    }
    EXPECT_NEAR(integral / fine.volumeMm3, 1.0, 0.05);
    // Order of magnitude for this robot: a few litres.
    EXPECT_GT(fine.volumeMm3, 2e6);
    EXPECT_LT(fine.volumeMm3, 2e7);
}

TEST(Workspace, SliceHasTheCentreAndNotTheFarCorner) {
    const DeltaKinematics kin;
    const WorkspaceSlice s = sliceWorkspace(kin, -250.0, 5.0);
    ASSERT_GT(s.columns, 0);
    const int centre = s.columns / 2;
    EXPECT_DOUBLE_EQ(s.x0Mm + centre * s.cellMm, 0.0);
    EXPECT_TRUE(s.at(centre, centre));
    EXPECT_FALSE(s.at(0, 0));
    EXPECT_GT(s.areaMm2, 0.0);
    // Every cell agrees with a direct IK call.
    for (int row = 0; row < s.rows; row += 7) {
        for (int col = 0; col < s.columns; col += 7) {
            const Position p(s.x0Mm + col * s.cellMm, s.y0Mm + row * s.cellMm, s.zMm);
            EXPECT_EQ(s.at(col, row), kin.inverse(p).ok()) << p.transpose();
        }
    }
}

TEST(Workspace, SliceAboveTheWorkspaceIsEmpty) {
    const DeltaKinematics kin;
    EXPECT_EQ(sliceWorkspace(kin, -10.0, 5.0).areaMm2, 0.0);
    EXPECT_EQ(sliceWorkspace(kin, 20.0, 5.0).areaMm2, 0.0);
}

TEST(Workspace, InvalidGeometryHasNoWorkspace) {
    const DeltaKinematics kin(test::makeGeometry(457, 115, 112, 10, -20, 89));
    EXPECT_FALSE(sampleWorkspace(kin).ok);
    EXPECT_EQ(sliceWorkspace(kin, -100).areaMm2, 0.0);
}

TEST(Workspace, LargerRobotHasLargerWorkspace) {
    const WorkspaceSample lab = sampleWorkspace(DeltaKinematics(), {6.0, 30});
    const WorkspaceSample abb = sampleWorkspace(
        DeltaKinematics(test::makeGeometry(567, 152, 524, 1244, -40, 90)), {30.0, 30});
    ASSERT_TRUE(lab.ok && abb.ok);
    EXPECT_GT(abb.volumeMm3, 50 * lab.volumeMm3);
}

TEST(Workspace, AHugeRobotIsRefusedBeforeAnythingIsAllocatedWithACellThatFits) {
    // f = e = rf = re = 1 km at 4 mm cells: ~10^18 cells, which used to end in std::bad_alloc.
    const DeltaKinematics huge(test::makeGeometry(1e6, 1e6, 1e6, 1e6, -20, 89));
    ASSERT_TRUE(huge.valid());
    const WorkspaceSample w = sampleWorkspace(huge);
    EXPECT_FALSE(w.ok);
    ASSERT_EQ(w.status, WorkspaceStatus::TooManyCells);
    EXPECT_GT(w.cellsNeeded, kMaxWorkspaceCells);
    EXPECT_EQ(w.testedCells, 0u);
    // The suggestion is a whole number of 0.1 mm that fits, and 0.1 mm less would not.
    ASSERT_GT(w.suggestedCellMm, 4.0);
    EXPECT_NEAR(w.suggestedCellMm * 10.0, std::round(w.suggestedCellMm * 10.0), 1e-6);
    EXPECT_EQ(sampleWorkspace(huge, {w.suggestedCellMm - 0.1, 90}).status,
              WorkspaceStatus::TooManyCells);
    EXPECT_NE(w.describe().find("more than the limit of 20000000"), std::string::npos)
        << w.describe();
}

TEST(Workspace, TheSuggestedCellSamplesWithinTheLimit) {
    // The lab robot at 0.5 mm needs more than the limit; at the suggested cell it is sampled.
    const DeltaKinematics lab;
    const WorkspaceSample fine = sampleWorkspace(lab, {0.5, 30});
    ASSERT_EQ(fine.status, WorkspaceStatus::TooManyCells);
    const WorkspaceSample fits = sampleWorkspace(lab, {fine.suggestedCellMm, 30});
    ASSERT_TRUE(fits.ok) << fits.describe();
    EXPECT_LE(fits.testedCells, kMaxWorkspaceCells);
    EXPECT_GT(fits.testedCells, kMaxWorkspaceCells / 2); // the finest cell that fits, near it
}

TEST(Workspace, TheLabRobotAtTheDefaultCellNeedsAboutOnePercentOfTheLimit) {
    const WorkspaceSample w = sampleWorkspace(DeltaKinematics(), {4.0, 30});
    ASSERT_TRUE(w.ok);
    EXPECT_EQ(w.status, WorkspaceStatus::Ok);
    EXPECT_LT(w.testedCells, kMaxWorkspaceCells / 50);
    EXPECT_GT(w.testedCells, kMaxWorkspaceCells / 200);
}

TEST(Workspace, AHugeRobotHasNoSlice) {
    const DeltaKinematics huge(test::makeGeometry(1e6, 1e6, 1e6, 1e6, -20, 89));
    const WorkspaceSlice s = sliceWorkspace(huge, -1e6, 2.0);
    EXPECT_EQ(s.columns, 0);
    EXPECT_TRUE(s.reachable.empty());
}

} // namespace
} // namespace deltalab::core
