#pragma once

/// The register table: every register, coil and input of the Modbus map as one row — address,
/// type, name, unit, who may write it, default, limits and a one-line meaning, and for the
/// virtual robot's parameters where the value lives in RobotParameters. It is the one source
/// of the map: the server (sim::RobotRegisters) serves the parameters through it, the
/// pendant's Virtual robot and Dimensions windows build their fields and read ranges from it,
/// the traffic log decodes floats with it, and the tables of docs/register-map.md are
/// generated from it (a test fails when they disagree). The addresses code refers to by name
/// are the constants of register_map.h, which the rows use. Pure C++17, no Qt.
///
/// Adding a parameter: a member in RobotParameters (with its default), one row here, and its
/// use in the model (docs/architecture.md, "Add a register or parameter").

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <deltalab/core/register_map.h>
#include <deltalab/core/robot_parameters.h>

namespace deltalab::core::regs {

/// How a row's value is held.
enum class Type : std::uint8_t {
    Bit,    ///< a coil or a discrete input
    Float,  ///< IEEE-754 single precision in two registers, in the link's word order
    UInt16, ///< one register holding a whole number
    Bits,   ///< one register of flags
};

/// Who may write a row, and who a connection writes as. A read-only (observer) connection
/// writes nothing at all; a connection to the robot's port (a pendant, deltactl, a PLC) is a
/// Student; one to deltasim's instructor port is an Instructor.
enum class Writer : std::uint8_t {
    Nobody,     ///< measured or reported by the robot: read-only for everyone
    Student,    ///< the student's commands (the move block, the outputs): the robot's port only
    Instructor, ///< the instructor port only (the faults); deltasim's flags and config set it too
    Anyone,     ///< the robot's port and the instructor port (the parameters, HOLD)
};

/// The Virtual robot window's tab a parameter shows on.
enum class Page : std::uint8_t { None, Status, Mass, Motor, Pid, Geometry, Faults };

/// The values a row accepts: lo … hi, lo itself excluded when loOpen ("> 0").
struct Limits {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;

    static Limits any() { return {}; }
    static Limits positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
    static Limits atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
    static Limits between(double lo, double hi) { return {lo, hi}; }

    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && v <= hi; }
    /// "> 0", "≥ 0", "1–100", "" for any value.
    std::string describe() const;
};

/// One row of the table.
struct RegisterInfo {
    Table table = Table::HoldingRegisters;
    std::uint16_t address = 0;
    Type type = Type::UInt16;
    /// Consecutive items this row stands for (DO[1]…DO[16]: 16 coils); 1 for every register.
    std::uint16_t count = 1;
    int joint = 0;         ///< 1–3 when the value belongs to one joint (or motor), else 0
    const char* name = ""; ///< short label for a panel field: "Kp", "Reached tolerance"
    const char* unit = ""; ///< "V/deg"; empty when the value has none
    Writer writer = Writer::Nobody;
    Limits limits;            ///< what a write may set
    double defaultValue = 0;  ///< for rows without `get`; NaN when there is none (a reading)
    const char* meaning = ""; ///< one line, for a tooltip and the documentation
    Page page = Page::None;
    int decimals = 3; ///< digits a panel shows
    /// Names of the values 0, 1, 2… separated by '|' ("none|joint 1 jammed|…"), or nullptr.
    const char* choices = nullptr;
    /// What 0 means when it is special ("never", "instant"), or nullptr.
    const char* zeroMeans = nullptr;
    /// Where a virtual-robot parameter lives; nullptr for the move block, the readings and
    /// the values the server holds outside RobotParameters (transport faults, time factor).
    double (*get)(const RobotParameters&) = nullptr;
    void (*set)(RobotParameters&, double) = nullptr;

    /// Registers one item takes (2 for a float, else 1).
    std::uint32_t width() const { return type == Type::Float ? 2u : 1u; }
    /// One past the last address of this row.
    std::uint32_t end() const { return std::uint32_t{address} + std::uint32_t{count} * width(); }
    bool writable(Writer who) const;
    /// The value a robot starts with: get(RobotParameters{}) or defaultValue.
    double defaultOf() const;
    /// "Kp, joint 1"; the name alone when the row belongs to no joint.
    std::string label() const;
    /// The name of `value` from `choices`, empty when there is none.
    std::string choice(int value) const;
};

/// Every row, in the order of the documentation (by table, then by address).
const std::vector<RegisterInfo>& registerTable();
/// The rows of one table, by address.
std::vector<const RegisterInfo*> rowsOf(Table table);
/// The rows shown on one page of the Virtual robot window, in table order.
std::vector<const RegisterInfo*> rowsOf(Page page);
/// The row whose first item starts at `address` (for a float: its first register).
const RegisterInfo* find(Table table, std::uint16_t address);
/// The row any of whose registers or items is `address` (the second half of a float too).
const RegisterInfo* findCovering(Table table, std::uint16_t address);

/// A run of addresses to read in one request.
struct Span {
    std::uint16_t first = 0;
    std::uint16_t count = 0;
};
/// The addresses of `rows` as few spans as possible: rows closer than `maxGap` registers are
/// joined (the reserved registers between them read 0), and no span is longer than
/// `maxCount` (125 for FC03/FC04).
std::vector<Span> spansOf(const std::vector<const RegisterInfo*>& rows, int maxGap = 8,
                          int maxCount = 125);

/// The robot's dimensions and joint limits (the Geometry page: f, e, rf, re, the limits) as
/// one span of holding registers, to read or write in one request.
Span geometrySpan();
/// The geometry in `count` registers read from geometrySpan() in word order `order`; all
/// lengths zero when `count` is short. validateGeometry() tells whether it makes sense.
DeltaGeometry decodeGeometry(const std::uint16_t* words, std::size_t count, WordOrder order);

/// The markdown table of the rows of `table` with from ≤ address < to, as docs/register-map.md
/// shows it (a header line, a separator line, a line per row).
std::string markdownTable(Table table, std::uint32_t from, std::uint32_t to);
/// `doc` with every generated table brought up to date. A generated table sits between
/// `<!-- register-table TABLE FROM TO -->` (TABLE: coils, discrete, holding or input) and
/// `<!-- end register-table -->`. Sets `*error` and returns `doc` unchanged for a bad marker.
std::string updateGeneratedTables(const std::string& doc, std::string* error = nullptr);

} // namespace deltalab::core::regs
