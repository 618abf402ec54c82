#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <system_error>
#include <utility>
#include <vector>

#include <deltalab/core/point_csv.h>
#include <deltalab/core/text_file.h>

#if !defined(_WIN32)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace deltalab::core {

namespace fs = std::filesystem;

std::string PointCsvError::toString() const {
    if (line == 0) {
        return path + ": " + message;
    }
    return path + ":" + std::to_string(line) + ": " + message;
}

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::string_view kHeader = "point,a1,a2,a3,v1,v2,v3,x,y,z";

/// A line-level failure; the reader adds the file and line.
struct LineError {
    std::string message;
};

std::string_view trim(std::string_view s) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; };
    while (!s.empty() && isSpace(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && isSpace(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](char c) {
        return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    });
    return out;
}

/// Most characters of a field an error message quotes: a 15 MB field must not flood a terminal.
constexpr std::size_t kQuotedFieldChars = 60;

/// `field` in double quotes for an error message: at most kQuotedFieldChars characters (cut at
/// a UTF-8 boundary, then "..." and the field's full size), control bytes as \xNN.
std::string quoteField(std::string_view field) {
    std::size_t cut = field.size();
    std::size_t characters = 0;
    for (std::size_t i = 0; i < field.size(); ++i) {
        const auto c = static_cast<unsigned char>(field[i]);
        if ((c & 0xC0u) != 0x80u && characters++ == kQuotedFieldChars) {
            cut = i;
            break;
        }
    }
    std::string out = "\"";
    for (std::size_t i = 0; i < cut; ++i) {
        const auto c = static_cast<unsigned char>(field[i]);
        if (c < 0x20u || c == 0x7Fu) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        } else {
            out += field[i];
        }
    }
    if (cut < field.size()) {
        out += "...\" (" + std::to_string(field.size()) + " bytes)";
    } else {
        out += '"';
    }
    return out;
}

/// Splits one line into fields: commas separate, spaces around a field are dropped, a field may
/// be quoted ("a, b", "say ""hi""") and keeps its inner spaces then.
std::optional<std::vector<std::string>> splitFields(std::string_view line, LineError* error) {
    std::vector<std::string> fields;
    std::string current;
    bool quoted = false;   // this field began with a quote
    bool inQuotes = false; // inside the quotes right now
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (inQuotes) {
            if (c != '"') {
                current += c;
            } else if (i + 1 < line.size() && line[i + 1] == '"') {
                current += '"';
                ++i;
            } else {
                inQuotes = false;
            }
        } else if (c == ',') {
            fields.push_back(quoted ? current : std::string(trim(current)));
            current.clear();
            quoted = false;
        } else if (quoted) {
            if (c != ' ' && c != '\t') {
                error->message = "unexpected text after a closing quote";
                return std::nullopt;
            }
        } else if (c == '"' && trim(current).empty()) {
            current.clear();
            quoted = true;
            inQuotes = true;
        } else {
            current += c;
        }
    }
    if (inQuotes) {
        error->message = "a quoted field is not closed";
        return std::nullopt;
    }
    fields.push_back(quoted ? current : std::string(trim(current)));
    return fields;
}

/// A finite number read without the C locale (a Qt application sets LC_NUMERIC from the user).
std::optional<double> parseNumber(const std::string& field, const char* name, LineError* error) {
    if (field.empty()) {
        error->message = std::string(name) + " is empty";
        return std::nullopt;
    }
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (*first == '+' && last - first > 1 && first[1] != '-') {
        ++first;
    }
    double value = 0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range) {
        error->message = std::string(name) + " " + quoteField(field) + " is out of range";
        return std::nullopt;
    }
    if (ec != std::errc() || ptr != last) {
        error->message = std::string(name) + " " + quoteField(field) + " is not a number";
        return std::nullopt;
    }
    if (!std::isfinite(value)) {
        error->message = std::string(name) + " " + quoteField(field) + " is not a finite number";
        return std::nullopt;
    }
    return value;
}

bool isNumber(const std::string& field) {
    LineError ignored;
    return parseNumber(field, "", &ignored).has_value();
}

/// Where each column sits in a row; -1 when absent.
struct Layout {
    bool headerless = true;
    std::size_t fieldCount = 0; ///< fields per row (with a header)
    int point = -1;
    std::array<int, 3> a{-1, -1, -1};
    std::array<int, 3> v{-1, -1, -1};
    std::array<int, 3> x{-1, -1, -1};

    bool hasAngles() const { return a[0] >= 0; }
    bool hasWorld() const { return x[0] >= 0; }
};

constexpr std::array<const char*, 3> kAngleNames{"a1", "a2", "a3"};
constexpr std::array<const char*, 3> kSpeedNames{"v1", "v2", "v3"};
constexpr std::array<const char*, 3> kWorldNames{"x", "y", "z"};

bool isColumnName(const std::string& field) {
    const std::string n = lower(field);
    if (n == "point" || n == "label" || n == "name") {
        return true;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        if (n == kAngleNames[i] || n == kSpeedNames[i] || n == kWorldNames[i]) {
            return true;
        }
    }
    return false;
}

/// A header is a line naming at least one known column and holding no number.
bool looksLikeHeader(const std::vector<std::string>& fields) {
    const bool named = std::any_of(fields.begin(), fields.end(), isColumnName);
    const bool numeric = std::any_of(fields.begin(), fields.end(), isNumber);
    return named && !numeric;
}

/// Drops the one empty field a trailing comma leaves, when the row has one field too many.
void dropTrailingEmpty(std::vector<std::string>* fields, std::size_t expected) {
    if (fields->size() == expected + 1 && fields->back().empty()) {
        fields->pop_back();
    }
}

std::optional<Layout> parseHeader(std::vector<std::string> fields, LineError* error) {
    if (!fields.empty() && fields.back().empty()) {
        fields.pop_back();
    }
    Layout layout;
    layout.headerless = false;
    layout.fieldCount = fields.size();
    const auto assign = [&](int* slot, const std::string& name, int column) {
        if (*slot >= 0) {
            error->message = "column " + quoteField(name) + " appears twice in the header";
            return false;
        }
        *slot = column;
        return true;
    };
    for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string n = lower(fields[c]);
        const int column = static_cast<int>(c);
        bool known = false;
        if (n == "point" || n == "label" || n == "name") {
            if (!assign(&layout.point, fields[c], column)) {
                return std::nullopt;
            }
            known = true;
        }
        for (std::size_t i = 0; i < 3 && !known; ++i) {
            int* slot = n == kAngleNames[i]   ? &layout.a[i]
                        : n == kSpeedNames[i] ? &layout.v[i]
                        : n == kWorldNames[i] ? &layout.x[i]
                                              : nullptr;
            if (slot != nullptr) {
                if (!assign(slot, fields[c], column)) {
                    return std::nullopt;
                }
                known = true;
            }
        }
        if (!known) {
            error->message = fields[c].empty()
                                 ? "column " + std::to_string(c + 1) + " of the header has no name"
                                 : "unknown column " + quoteField(fields[c]) +
                                       " (expected point, a1, a2, a3, v1, v2, v3, x, y, z)";
            return std::nullopt;
        }
    }
    const auto completeOrAbsent = [&](const std::array<int, 3>& cols,
                                      const std::array<const char*, 3>& names) {
        const auto present = std::count_if(cols.begin(), cols.end(), [](int c) { return c >= 0; });
        if (present == 0 || present == 3) {
            return true;
        }
        for (std::size_t i = 0; i < 3; ++i) {
            if (cols[i] < 0) {
                error->message = std::string("the header has no column ") + names[i];
            }
        }
        return false;
    };
    if (!completeOrAbsent(layout.a, kAngleNames) || !completeOrAbsent(layout.x, kWorldNames)) {
        return std::nullopt;
    }
    if (!layout.hasAngles() && !layout.hasWorld()) {
        error->message = "the header needs the columns a1, a2, a3 or x, y, z";
        return std::nullopt;
    }
    return layout;
}

std::string describePosition(const Position& p) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "world point (%.3f, %.3f, %.3f) mm", p.x(), p.y(), p.z());
    return buffer;
}

/// One row → a point (not yet checked against the robot's limits).
std::optional<TaughtPoint> parseRow(std::vector<std::string> fields, const Layout& layout,
                                    std::size_t row, const DeltaKinematics& kinematics,
                                    LineError* error) {
    TaughtPoint point;
    const auto speedAt = [&](int column, std::size_t i) -> bool {
        const auto c = static_cast<std::size_t>(column);
        if (column < 0 || c >= fields.size() || fields[c].empty()) {
            point.speedsDegPerS[static_cast<Eigen::Index>(i)] = 0.0;
            return true;
        }
        const auto v = parseNumber(fields[c], kSpeedNames[i], error);
        if (!v) {
            return false;
        }
        point.speedsDegPerS[static_cast<Eigen::Index>(i)] = *v;
        return true;
    };

    if (layout.headerless) {
        dropTrailingEmpty(&fields, 7);
        if (fields.size() < 4 || fields.size() > 7) {
            error->message = "expected label,a1,a2,a3[,v1,v2,v3] (4 to 7 fields), got " +
                             std::to_string(fields.size());
            return std::nullopt;
        }
        point.label = fields[0];
        for (std::size_t i = 0; i < 3; ++i) {
            const auto a = parseNumber(fields[i + 1], kAngleNames[i], error);
            if (!a) {
                return std::nullopt;
            }
            point.anglesDeg[static_cast<Eigen::Index>(i)] = *a;
        }
        for (std::size_t i = 0; i < 3; ++i) {
            if (!speedAt(static_cast<int>(i + 4), i)) {
                return std::nullopt;
            }
        }
    } else {
        dropTrailingEmpty(&fields, layout.fieldCount);
        if (fields.size() != layout.fieldCount) {
            error->message = "expected " + std::to_string(layout.fieldCount) +
                             " fields as in the header, got " + std::to_string(fields.size());
            return std::nullopt;
        }
        const auto field = [&](int column) -> const std::string& {
            return fields[static_cast<std::size_t>(column)];
        };
        if (layout.point >= 0) {
            point.label = field(layout.point);
        }
        std::size_t anglesGiven = 0;
        if (layout.hasAngles()) {
            for (int c : layout.a) {
                anglesGiven += field(c).empty() ? 0u : 1u;
            }
        }
        if (anglesGiven == 0 && layout.hasWorld()) {
            Position p;
            for (std::size_t i = 0; i < 3; ++i) {
                const auto v = parseNumber(field(layout.x[i]), kWorldNames[i], error);
                if (!v) {
                    return std::nullopt;
                }
                p[static_cast<Eigen::Index>(i)] = *v;
            }
            const IkResult ik = kinematics.inverse(p);
            if (!ik.ok()) {
                error->message = describePosition(p) + ": " + kinematics.describe(ik);
                return std::nullopt;
            }
            point.anglesDeg = ik.angles;
        } else {
            for (std::size_t i = 0; i < 3; ++i) {
                const auto a = parseNumber(field(layout.a[i]), kAngleNames[i], error);
                if (!a) {
                    return std::nullopt;
                }
                point.anglesDeg[static_cast<Eigen::Index>(i)] = *a;
            }
        }
        for (std::size_t i = 0; i < 3; ++i) {
            if (!speedAt(layout.v[i], i)) {
                return std::nullopt;
            }
        }
    }
    if (point.label.empty()) {
        point.label = "P[" + std::to_string(row + 1) + "]";
    }
    return point;
}

PointCsvReadResult failure(const std::string& path, std::size_t line, std::string message) {
    PointCsvReadResult result;
    result.error = {path, line, std::move(message)};
    return result;
}

/// Shortest text that reads back as exactly `value`.
void appendExact(std::string* out, double value) {
    char buffer[64];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out->append(buffer, ec == std::errc() ? ptr : buffer);
}

/// `value` with 3 decimals, independent of the C locale.
void appendFixed3(std::string* out, double value) {
    char buffer[64];
    const auto [ptr, ec] =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 3);
    out->append(buffer, ec == std::errc() ? ptr : buffer);
}

void appendLabel(std::string* out, const std::string& label) {
    const bool needsQuotes = label.find_first_of(",\"") != std::string::npos ||
                             (!label.empty() && (label.front() == ' ' || label.back() == ' ' ||
                                                 label.front() == '\t' || label.back() == '\t'));
    if (!needsQuotes) {
        out->append(label);
        return;
    }
    out->push_back('"');
    for (char c : label) {
        if (c == '"') {
            out->push_back('"');
        }
        out->push_back(c);
    }
    out->push_back('"');
}

/// Why `point` cannot be written so that it reads back the same, or nullopt. Reachability is
/// not required: angles stay as taught when the geometry changes.
std::optional<std::string> unwritable(const TaughtPoint& point, PointCsvFormat format) {
    if (!point.anglesDeg.allFinite()) {
        return std::string("an angle is not a finite number");
    }
    if (!point.speedsDegPerS.allFinite() || (point.speedsDegPerS.array() < 0.0).any()) {
        return std::string("a speed is negative or not a finite number");
    }
    if (format == PointCsvFormat::DeltaLab &&
        point.label.find_first_of("\r\n") != std::string::npos) {
        return std::string("the label contains a line break");
    }
    return std::nullopt;
}

std::string systemMessage(int errorNumber) {
    return std::generic_category().message(errorNumber);
}

PointCsvWriteResult writeFailure(const std::string& path, std::string message) {
    PointCsvWriteResult result;
    result.error = {path, 0, std::move(message)};
    return result;
}

/// A name for the temporary file next to `target`, unlikely to exist already.
fs::path temporaryName(const fs::path& target, std::mt19937_64* random) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, ".tmp-%016llx",
                  static_cast<unsigned long long>((*random)()));
    return dir / ("." + target.filename().string() + suffix);
}

#if !defined(_WIN32)

/// Writes `text` to a new file `tmp` and fsyncs it; errno-style message on failure.
std::optional<std::string> writeNewFile(const fs::path& tmp, const std::string& text,
                                        const fs::path& target, bool* exists) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        *exists = errno == EEXIST;
        return "cannot create a temporary file in " + tmp.parent_path().string() + ": " +
               systemMessage(errno);
    }
    *exists = false;
    // Keep the permissions of the file being replaced.
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) {
        (void)::fchmod(fd, st.st_mode & 07777);
    }
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int e = errno;
            ::close(fd);
            return "cannot write the temporary file: " + systemMessage(e);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const int e = errno;
        ::close(fd);
        return "cannot flush the temporary file: " + systemMessage(e);
    }
    if (::close(fd) != 0) {
        return "cannot close the temporary file: " + systemMessage(errno);
    }
    return std::nullopt;
}

/// Makes the rename itself durable; best effort (some filesystems refuse fsync on directories).
void syncDirectory(const fs::path& dir) {
    const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)::fsync(fd);
        ::close(fd);
    }
}

#else

std::optional<std::string> writeNewFile(const fs::path& tmp, const std::string& text,
                                        const fs::path&, bool* exists) {
    std::error_code ec;
    *exists = fs::exists(tmp, ec);
    if (*exists) {
        return "the temporary file " + tmp.string() + " exists";
    }
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
        return "cannot create a temporary file in " + tmp.parent_path().string();
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
        return "cannot write the temporary file";
    }
    out.close();
    if (!out) {
        return "cannot close the temporary file";
    }
    return std::nullopt;
}

void syncDirectory(const fs::path&) {}

#endif

} // namespace

PointCsvReadResult PointCsv::readText(std::string_view text, const std::string& displayName,
                                      const DeltaKinematics& kinematics) {
    if (text.size() > kMaxFileBytes) {
        return failure(displayName, 0,
                       "the file is larger than " + std::to_string(kMaxFileBytes) + " bytes");
    }
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) {
        text.remove_prefix(kUtf8Bom.size());
    }
    std::vector<TaughtPoint> points;
    std::optional<Layout> layout;
    std::size_t lineNumber = 0;
    std::size_t skippedEmptyRows = 0;
    while (!text.empty()) {
        ++lineNumber;
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        if (trim(line).empty()) {
            continue;
        }
        if (line.find('\0') != std::string_view::npos) {
            return failure(displayName, lineNumber, "the line holds a NUL byte (not a text file?)");
        }
        LineError error;
        auto fields = splitFields(line, &error);
        if (!fields) {
            return failure(displayName, lineNumber, error.message);
        }
        // The original tool's grid saved its blank new row as " , , , , , ,"; its replay
        // skipped such rows, and so do we (a row with only some cells empty is still an error).
        if (std::all_of(fields->begin(), fields->end(),
                        [](const std::string& f) { return f.empty(); })) {
            ++skippedEmptyRows;
            continue;
        }
        if (!layout) {
            if (looksLikeHeader(*fields)) {
                layout = parseHeader(std::move(*fields), &error);
                if (!layout) {
                    return failure(displayName, lineNumber, error.message);
                }
                continue;
            }
            layout = Layout{};
        }
        auto point = parseRow(std::move(*fields), *layout, points.size(), kinematics, &error);
        if (!point) {
            return failure(displayName, lineNumber, error.message);
        }
        const PointCheck check = PointList::checkPoint(*point, kinematics, points.size());
        if (!check.ok()) {
            return failure(displayName, lineNumber, check.message);
        }
        points.push_back(std::move(*point));
    }
    PointCsvReadResult result;
    result.ok = true;
    result.points = PointList(std::move(points));
    result.skippedEmptyRows = skippedEmptyRows;
    result.format =
        layout && layout->headerless ? PointCsvFormat::Original : PointCsvFormat::DeltaLab;
    return result;
}

PointCsvReadResult PointCsv::read(const std::string& path, const DeltaKinematics& kinematics) {
    const TextFileRead file = readTextFile(path, kMaxFileBytes);
    if (!file.ok()) {
        return failure(path, 0, file.describe(kMaxFileBytes));
    }
    return readText(file.text, path, kinematics);
}

std::string PointCsv::toText(const PointList& points, const DeltaKinematics& kinematics,
                             PointCsvFormat format) {
    std::string out;
    out.reserve(64 * (points.size() + 1));
    const bool original = format == PointCsvFormat::Original;
    if (!original) {
        out.append(kHeader).push_back('\n');
    }
    for (std::size_t row = 0; row < points.size(); ++row) {
        const TaughtPoint& p = points[row];
        if (original) {
            out.append("P[" + std::to_string(row + 1) + "]"); // the old tool numbers by row
        } else {
            appendLabel(&out, p.label);
        }
        for (Eigen::Index i = 0; i < 3; ++i) {
            out.push_back(',');
            appendExact(&out, p.anglesDeg[i]);
        }
        for (Eigen::Index i = 0; i < 3; ++i) {
            out.push_back(',');
            appendExact(&out, p.speedsDegPerS[i]);
        }
        if (original) {
            out.append(",\n"); // the trailing comma the old tool writes and expects
            continue;
        }
        const FkResult fk = kinematics.forward(p.anglesDeg);
        for (Eigen::Index i = 0; i < 3; ++i) {
            out.push_back(',');
            if (fk.ok()) {
                appendFixed3(&out, fk.position[i]);
            }
        }
        out.push_back('\n');
    }
    return out;
}

PointCsvWriteResult PointCsv::write(const std::string& path, const PointList& points,
                                    const DeltaKinematics& kinematics, PointCsvFormat format) {
    for (std::size_t row = 0; row < points.size(); ++row) {
        if (auto why = unwritable(points[row], format)) {
            return writeFailure(path, "row " + std::to_string(row + 1) + " (" +
                                          quoteField(points[row].label) +
                                          ") cannot be saved: " + *why);
        }
    }
    if (path.empty()) {
        return writeFailure(path, "no file name given");
    }
    const fs::path target(path);
    std::error_code ec;
    if (fs::is_directory(target, ec)) {
        return writeFailure(path, "is a directory; cannot save a point list over it");
    }
    const std::string text = toText(points, kinematics, format);

    std::mt19937_64 random(std::random_device{}());
    fs::path tmp;
    std::optional<std::string> problem;
    bool tmpExists = false;
    for (int attempt = 0; attempt < 8; ++attempt) {
        tmp = temporaryName(target, &random);
        problem = writeNewFile(tmp, text, target, &tmpExists);
        if (!problem || !tmpExists) {
            break;
        }
    }
    if (problem) {
        if (!tmpExists) { // a name collision leaves someone else's file alone
            fs::remove(tmp, ec);
        }
        return writeFailure(path, *problem);
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return writeFailure(path, "cannot replace the file: " + ec.message());
    }
    syncDirectory(target.parent_path());
    PointCsvWriteResult result;
    result.ok = true;
    return result;
}

} // namespace deltalab::core
