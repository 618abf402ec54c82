#pragma once

/// Reading and writing point lists as CSV (docs/design.md §6).
///
/// Written format (one header line, then one row per point, "\n" line endings, UTF-8, no BOM):
///
///     point,a1,a2,a3,v1,v2,v3,x,y,z
///     P[1],10,20,30,0,0,0,-0.000,-36.611,-283.246
///
/// a1..a3 are the motor angles [deg] and v1..v3 the joint speed limits [deg/s] (0 = robot
/// default), written in the shortest form that reads back to the same double, so save → load
/// is exact. x, y, z [mm, 3 decimals] are informational: the forward kinematics of the angles
/// with the robot given to write(), left empty for a row that has no pose. Labels holding a comma
/// or a double quote are quoted ("a, b" / "say ""hi""").
///
/// Read formats (the first non-blank line decides):
/// - A header: column names out of point (or label, name), a1, a2, a3, v1, v2, v3, x, y, z in
///   any order, case-insensitive. It needs a1..a3 or x, y, z. Each row then has exactly that
///   many fields (one extra empty field from a trailing comma is allowed).
///   - A row with a1..a3 uses them; its x, y, z fields are ignored whatever they hold — the
///     angles are the truth.
///   - A row whose a1..a3 are all empty (or a header without them) is a world point: x, y, z
///     [mm] go through inverse kinematics with the given robot; no solution is an error.
///   - Empty or missing v fields are 0; an empty or missing point field becomes "P[row]".
/// - No header: the original tool's rows `label,a1,a2,a3[,v1,v2,v3]`, usually with a trailing
///   comma (`P[1],10,20,30,0,0,0,`); missing speeds are 0.
/// - Everywhere: an optional UTF-8 BOM, LF or CRLF line endings, blank lines skipped, spaces
///   around fields ignored, numbers read independently of the C locale.
/// - Rows whose cells are all empty (`" , , , , , ,"`, the blank new row the original tool's grid
///   saved) are skipped and counted in skippedEmptyRows; a row with only some cells empty is
///   still an error.
///
/// Loading is all-or-nothing: the first bad line gives an error `file:line: reason` (line is the
/// 1-based line in the file) and no list. Every point is checked with PointList::checkPoint
/// (finite values, joint limits, reachability, speeds ≥ 0). An error quotes at most 60
/// characters of a field. Only a regular file is read (text_file.h): a FIFO, device or
/// directory gives "file: not a regular file".
///
/// PointCsvFormat::Original writes what the original tool reads: no header, one row
/// `P[n],a1,a2,a3,v1,v2,v3,` per point (n = the row, from 1, since that tool has no labels;
/// numbers as above; no x, y, z).
///
/// Saving is atomic: the text goes to a temporary file in the target's directory, is flushed
/// (and fsync'ed on POSIX), then renamed over the target. On any failure the target is left as
/// it was, the temporary file is removed, and the error names the target file.
///
/// No function throws; filesystem errors come back in the result.

#include <cstddef>
#include <string>
#include <string_view>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>

namespace deltalab::core {

/// Where and why reading or writing failed.
struct PointCsvError {
    std::string path;     ///< the file as the caller named it (or readText's displayName)
    std::size_t line = 0; ///< 1-based line in the file; 0 when the error concerns the whole file
    std::string message;  ///< e.g. "a2 \"abc\" is not a number"

    /// "path:line: message", or "path: message" when line is 0 (docs/design.md §8's format).
    std::string toString() const;
};

/// The two ways of writing a list: DeltaLab's with a header (the default), or the original
/// tool's headerless rows.
enum class PointCsvFormat { DeltaLab, Original };

struct PointCsvReadResult {
    bool ok = false;
    PointList points;                 ///< the loaded list when ok, else empty
    PointCsvError error;              ///< meaningful only when !ok
    std::size_t skippedEmptyRows = 0; ///< rows of only empty cells, skipped
    /// Original when the file had no header (the original tool's rows), else DeltaLab.
    PointCsvFormat format = PointCsvFormat::DeltaLab;
};

struct PointCsvWriteResult {
    bool ok = false;
    PointCsvError error; ///< meaningful only when !ok
};

class PointCsv {
public:
    /// Files larger than this are refused rather than read into memory. [bytes]
    static constexpr std::size_t kMaxFileBytes = 16u * 1024u * 1024u;

    /// Reads the file at `path`; world rows are solved and every point checked with `kinematics`.
    static PointCsvReadResult read(const std::string& path, const DeltaKinematics& kinematics);
    /// Same as read() for text already in memory; `displayName` is used as the error's path.
    static PointCsvReadResult readText(std::string_view text, const std::string& displayName,
                                       const DeltaKinematics& kinematics);

    /// The CSV text write() stores for `points` (x, y, z from `kinematics`). Meant for points
    /// write() accepts; a non-finite value would come out as "nan"/"inf".
    static std::string toText(const PointList& points, const DeltaKinematics& kinematics,
                              PointCsvFormat format = PointCsvFormat::DeltaLab);
    /// Writes atomically to `path` in `format`. Refuses (touching nothing) a list that could not
    /// be read back as written: a label with a line break (DeltaLab format), a NaN/Inf angle, a
    /// negative or non-finite speed. Points outside the workspace or the limits are written (angles
    /// are kept as taught when the geometry changes); read() will report them.
    static PointCsvWriteResult write(const std::string& path, const PointList& points,
                                     const DeltaKinematics& kinematics,
                                     PointCsvFormat format = PointCsvFormat::DeltaLab);
};

} // namespace deltalab::core
