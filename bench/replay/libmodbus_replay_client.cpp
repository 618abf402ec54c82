/// deltalab_libmodbus_replay HOST PORT FILE.csv: the baseline replay client of
/// docs/benchmarks.md ("Replay pace"), written against libmodbus only (no Qt, no DeltaLab link):
/// a blocking client that reads the robot's last completed sequence, then for every row of the
/// point file writes the move block (FC16 of holding 0–13: angles, speeds, sequence, override)
/// and reads the status (FC04 of input 0–21) right after the acknowledgement, again and again
/// until it shows the row's sequence completed; then the next row. It is what a minimal,
/// well-written replay tool does, and `deltactl replay` is measured against it, process start
/// included.
///
/// The CSV is DeltaLab's or the original tool's (`P[n],a1,a2,a3,v1,v2,v3`, a header line is
/// skipped). Exit 0 when every row was reached, 1 on a usage or file error, 3 on a Modbus error.

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <modbus.h>

#include <deltalab/core/register_map.h>

namespace {

namespace regs = deltalab::core::regs;

struct Row {
    std::array<float, 6> values{}; ///< a1, a2, a3 [deg], v1, v2, v3 [deg/s]
};

bool readRows(const char* path, std::vector<Row>* rows) {
    std::ifstream in(path);
    if (!in) {
        return false;
    }
    std::string line;
    while (std::getline(in, line)) {
        std::stringstream cells(line);
        std::string label;
        std::getline(cells, label, ',');
        Row row;
        bool ok = true;
        for (float& v : row.values) {
            std::string cell;
            if (!std::getline(cells, cell, ',')) {
                ok = false;
                break;
            }
            char* end = nullptr;
            v = std::strtof(cell.c_str(), &end);
            ok = ok && end != cell.c_str();
        }
        if (ok) {
            rows->push_back(row); // a header line does not parse and is skipped
        }
    }
    return true;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s HOST PORT FILE.csv\n", argv[0]);
        return 1;
    }
    std::vector<Row> rows;
    if (!readRows(argv[3], &rows) || rows.empty()) {
        std::fprintf(stderr, "%s: no rows\n", argv[3]);
        return 1;
    }
    modbus_t* ctx = modbus_new_tcp(argv[1], std::atoi(argv[2]));
    if (ctx == nullptr || modbus_set_slave(ctx, regs::kDefaultUnitId) != 0 ||
        modbus_set_response_timeout(ctx, 1, 0) != 0 || modbus_connect(ctx) != 0) {
        std::fprintf(stderr, "cannot connect: %s\n", modbus_strerror(errno));
        if (ctx != nullptr) {
            modbus_free(ctx);
        }
        return 3;
    }
    std::array<std::uint16_t, regs::kInputCount> input{};
    int code = 0;
    if (modbus_read_input_registers(ctx, regs::kInputAngles, regs::kInputCount, input.data()) !=
        regs::kInputCount) {
        code = 3;
    }
    std::uint16_t sequence = input[regs::kInputCompletedSequence];
    for (std::size_t r = 0; code == 0 && r < rows.size(); ++r) {
        std::array<std::uint16_t, regs::kHoldMoveBlockCount> block{};
        for (std::size_t k = 0; k < 6; ++k) {
            const auto words = regs::encodeFloat(rows[r].values[k]);
            block[2 * k] = words[0];
            block[2 * k + 1] = words[1];
        }
        sequence = static_cast<std::uint16_t>(sequence % 65535u + 1u);
        block[regs::kHoldSequence] = sequence;
        block[regs::kHoldOverride] = 100;
        if (modbus_write_registers(ctx, regs::kHoldTarget, regs::kHoldMoveBlockCount,
                                   block.data()) != regs::kHoldMoveBlockCount) {
            code = 3;
            break;
        }
        for (;;) {
            if (modbus_read_input_registers(ctx, regs::kInputAngles, regs::kInputCount,
                                            input.data()) != regs::kInputCount) {
                code = 3;
                break;
            }
            if ((input[regs::kInputStatus] & regs::kStatusReached) != 0 &&
                input[regs::kInputCompletedSequence] == sequence) {
                std::printf("row %zu reached\n", r + 1);
                break;
            }
        }
    }
    if (code != 0) {
        std::fprintf(stderr, "modbus error: %s\n", modbus_strerror(errno));
    }
    modbus_close(ctx);
    modbus_free(ctx);
    return code;
}
