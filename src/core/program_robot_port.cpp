#include <deltalab/core/enum_names.h>
#include <deltalab/core/program_robot_port.h>
#include <deltalab/core/register_map.h>

namespace deltalab::core {

const char* toString(IoSignal signal) {
    static constexpr EnumName<IoSignal> kNames[] = {
        {IoSignal::RI, "RI"}, {IoSignal::DI, "DI"}, {IoSignal::RO, "RO"}, {IoSignal::DO, "DO"}};
    return nameOf(signal, kNames);
}

int signalCountInMap(IoSignal signal) {
    switch (signal) {
    case IoSignal::RI: return 1; // the effector sensor, coil 2
    case IoSignal::DI: return regs::kDigitalInputCount;
    case IoSignal::RO: return regs::kRobotOutputCount;
    case IoSignal::DO: return regs::kDigitalOutputCount;
    }
    return 0;
}

std::optional<std::string> ProgramRobotPort::signalProblem(IoSignal signal, int index) const {
    const int count = signalCountInMap(signal);
    if (index >= 1 && index <= count) {
        return std::nullopt;
    }
    const std::string name = toString(signal);
    return name + "[" + std::to_string(index) + "] is not in the register map (" + name +
           (count == 1 ? "[1] only" : "[1.." + std::to_string(count) + "]") + ")";
}

} // namespace deltalab::core
