#pragma once

/// The work cell around the virtual robot (docs/design.md §5.4): a table, bins, a conveyor belt
/// with a photo-eye and the floor, as plain values in the robot's frame (origin at the base
/// centre, z up, every position [mm]). The parts themselves are RobotParameters::objects; what
/// happens to them (picked, carried, released, placed) is the simulation's (sim/cell.h). No Qt.

#include <cstdint>
#include <string>
#include <vector>

namespace deltalab::core {

/// A table: an axis-aligned rectangle with its top surface; solid below the top.
struct CellTable {
    bool present = false;
    double xMinMm = -150; ///< [mm]
    double xMaxMm = 150;  ///< [mm]
    double yMinMm = -150; ///< [mm]
    double yMaxMm = 150;  ///< [mm]
    double topZMm = -300; ///< [mm]
};

/// An open box standing in the cell: a part released with its centre over the inside lands
/// on its floor (or on the parts already in it) and counts as placed in it.
struct CellBin {
    std::string name;
    double xMm = 0;         ///< centre [mm]
    double yMm = 0;         ///< centre [mm]
    double widthMm = 80;    ///< inside, along x [mm]
    double depthMm = 80;    ///< inside, along y [mm]
    double floorZMm = -300; ///< inside bottom [mm]
    double rimZMm = -270;   ///< top of the walls [mm]
    double wallMm = 3;      ///< wall thickness, outside the inside size [mm]
};

/// A conveyor belt along the line from its start to its end. While its output is on it moves
/// the parts on it towards the end at its speed, and a new part arrives at its start every
/// interval (the first when it starts), up to `partCount` in all. A part whose centre passes
/// the end falls off it: missed. The photo-eye across the belt at `eyeAtMm` from the start is
/// on while a part's body is in its beam.
struct CellBelt {
    bool present = false;
    double startXMm = -150;   ///< start of the centre line [mm]
    double startYMm = 100;    ///< [mm]
    double endXMm = 150;      ///< end of the centre line [mm]
    double endYMm = 100;      ///< [mm]
    double widthMm = 60;      ///< [mm]
    double topZMm = -290;     ///< the belt's surface [mm]
    double speedMmPerS = 40;  ///< [mm/s]
    int runOutput = 1;        ///< DO[n] that runs it
    double partIntervalS = 5; ///< running time between two arriving parts [s]
    int partCount = 5;        ///< parts that arrive in all
    double partRadiusMm = 15; ///< [mm]
    double partHeightMm = 20; ///< [mm]
    double partMassKg = 0.2;  ///< [kg]
    double eyeAtMm = 150;     ///< photo-eye, from the start along the belt [mm]
    int eyeInput = 1;         ///< DI[n] that the photo-eye drives
};

/// What a collision hit: the values of input register kInputCollisionKind.
enum class CollisionKind : std::uint16_t {
    None = 0,
    Table = 1,
    BinWall = 2,
    BinFloor = 3,
    Belt = 4,
    Floor = 5,
};

/// "effector hit the table at z = -290.0 mm", "held part hit the wall of bin 'A' at z = …";
/// `bin` names the bin of BinWall / BinFloor ("bin 'A'"; "a bin" when empty). "" for None.
std::string describeCollision(CollisionKind kind, bool byPart, double zMm,
                              const std::string& bin = {});

struct CellScene {
    CellTable table;
    std::vector<CellBin> bins;
    CellBelt belt;
    double floorZMm = -450; ///< the floor around everything [mm]
};

} // namespace deltalab::core
