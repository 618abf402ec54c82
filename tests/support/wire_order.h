#pragma once

/// What the wire-order tests share: a program mixing RO/DO writes, waits and J/L moves, the
/// order its writes must reach the robot in, and the writes a FaultProxy saw, condensed to the
/// same form ("RO[3]=ON", "move P[2]": the targets of one move — one for J, a stream for L —
/// are one entry, named after the taught point the last of them is).

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <QStringList>

#include "fault_proxy.h"

namespace deltalab::test {

/// Joint angles [deg] of the points the program moves between (its /POS is joint angles too).
inline const std::vector<std::array<double, 3>>& wireOrderPoints() {
    static const std::vector<std::array<double, 3>> points{{30, 30, 30}, {40, 20, 50}};
    return points;
}

/// The program: outputs around and between J and L moves, a time wait and a wait on an input
/// it set itself, and an output right before END (the one that used to be lost).
inline QString wireOrderProgram() {
    return QStringLiteral("/PROG WIREORDER\n"
                          "/MN\n"
                          " 1:  RO[1]=ON ;\n"
                          " 2:  RO[2]=OFF ;\n"
                          " 3:  RO[3]=ON ;\n"
                          " 4:  J P[1] 100% FINE ;\n"
                          " 5:  DO[1]=ON ;\n"
                          " 6:  WAIT DO[1]=ON ;\n"
                          " 7:  L P[2] 500mm/sec FINE ;\n"
                          " 8:  DO[2]=ON ;\n"
                          " 9:  WAIT 0.05(sec) ;\n"
                          "10:  RO[1]=OFF ;\n"
                          "11:  J P[1] 100% FINE ;\n"
                          "12:  DO[1]=OFF ;\n"
                          "13:  DO[2]=OFF ;\n"
                          "14:  END ;\n"
                          "/POS\n"
                          "P[1]{\n"
                          "   GP1:\n"
                          "\tUF : 0, UT : 1,\n"
                          "\tJ1=    30.000 deg,\tJ2=    30.000 deg,\tJ3=    30.000 deg\n"
                          "};\n"
                          "P[2]{\n"
                          "   GP1:\n"
                          "\tUF : 0, UT : 1,\n"
                          "\tJ1=    40.000 deg,\tJ2=    20.000 deg,\tJ3=    50.000 deg\n"
                          "};\n"
                          "/END\n");
}

/// The order the robot must receive the program's writes in.
inline QStringList wireOrderExpected() {
    return {"RO[1]=ON", "RO[2]=OFF", "RO[3]=ON",  "move P[1]", "DO[1]=ON", "move P[2]",
            "DO[2]=ON", "RO[1]=OFF", "move P[1]", "DO[1]=OFF", "DO[2]=OFF"};
}

/// "RO[1]", "DO[3]" for a coil address of the register map; "coil N" for any other.
inline QString coilName(int address) {
    if (address == 0) {
        return QStringLiteral("RO[1]");
    }
    if (address >= 3 && address <= 9) {
        return QStringLiteral("RO[%1]").arg(address - 1);
    }
    if (address >= 16 && address <= 31) {
        return QStringLiteral("DO[%1]").arg(address - 15);
    }
    return QStringLiteral("coil %1").arg(address);
}

/// The writes among `requests` (a FaultProxy's), condensed. `unacknowledged` gets the writes the
/// robot did not answer with a normal reply (none when every output was acknowledged).
inline QStringList wireOrderSeen(const std::vector<FaultProxy::Request>& requests,
                                 QStringList* unacknowledged) {
    QStringList seen;
    bool inMove = false;
    QString lastTarget;
    auto closeMove = [&] {
        if (inMove) {
            seen << QStringLiteral("move ") + lastTarget;
            inMove = false;
        }
    };
    for (const FaultProxy::Request& r : requests) {
        if (r.functionCode == 5) {
            closeMove();
            const bool on = !r.registers.isEmpty() && r.registers[0] == 0xFF00;
            seen << coilName(r.address) + (on ? QStringLiteral("=ON") : QStringLiteral("=OFF"));
            if (r.replyFunctionCode != 5) {
                *unacknowledged << seen.last();
            }
        } else if (FaultProxy::isTargetWrite(r) && r.registers.size() >= 6) {
            inMove = true;
            std::array<double, 3> target{};
            for (int k = 0; k < 3; ++k) {
                const quint32 bits =
                    (static_cast<quint32>(r.registers[2 * k]) << 16) | r.registers[2 * k + 1];
                float value = 0;
                std::memcpy(&value, &bits, sizeof value);
                target[static_cast<std::size_t>(k)] = value;
            }
            lastTarget = QStringLiteral("(%1, %2, %3)")
                             .arg(target[0], 0, 'f', 3)
                             .arg(target[1], 0, 'f', 3)
                             .arg(target[2], 0, 'f', 3);
            const auto& points = wireOrderPoints();
            for (std::size_t p = 0; p < points.size(); ++p) {
                bool same = true;
                for (std::size_t k = 0; k < 3; ++k) {
                    same = same && std::abs(points[p][k] - target[k]) < 1e-4;
                }
                if (same) {
                    lastTarget = QStringLiteral("P[%1]").arg(p + 1);
                }
            }
            if (r.replyFunctionCode != 16) {
                *unacknowledged << QStringLiteral("target ") + lastTarget;
            }
        } else if (r.functionCode == 15 || r.functionCode == 6 || r.functionCode == 16) {
            closeMove();
            seen << QStringLiteral("FC%1 at %2").arg(r.functionCode).arg(r.address);
        }
    }
    closeMove();
    return seen;
}

} // namespace deltalab::test
