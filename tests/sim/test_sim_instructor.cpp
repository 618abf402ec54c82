// The instructor port over real sockets on 127.0.0.1, with libmodbus as the client: what it may
// write (faults, parameters, HOLD) and what it is refused (the student's moves and outputs,
// exception 02), what the robot's port keeps refusing (the faults), and that it is spared the
// transport faults it sets.

#include <cerrno>
#include <functional>
#include <unistd.h>

#include <gtest/gtest.h>

#include <deltalab/core/register_map.h>

#include "server_fixture.h"

namespace {

namespace regs = deltalab::core::regs;
using deltalab::sim::SimConfig;
using deltalab::sim::VirtualRobotServer;
using namespace deltalab::test;

SimConfig instructedConfig() {
    SimConfig config = testConfig();
    config.instructorPort = 0; // ServerThread picks a free one
    return config;
}

struct StudentWrite {
    const char* name;
    std::function<int(modbus_t*)> write; ///< accepted on the robot's port
};

class SimServerInstructorRefusal : public ::testing::TestWithParam<StudentWrite> {};

TEST_P(SimServerInstructorRefusal, AStudentsCommandGetsIllegalDataAddressAndChangesNothing) {
    ServerThread server(instructedConfig());
    ASSERT_NE(server.instructorPort(), 0);
    ASSERT_NE(server.instructorPort(), server.port());
    auto student = connectClient(server.port());
    auto instructor = connectClient(server.instructorPort());
    ASSERT_TRUE(student && instructor);
    ASSERT_TRUE(writeTarget(student.get(), 5, 6, 7));
    // A fault written on the robot's port is refused with reason 7 (read-only) first, so that
    // the view holds that reason already.
    EXPECT_EQ(modbus_write_register(student.get(), regs::kParFaultStalledMotor, 1), -1);
    const View before = viewOf(student.get());
    ASSERT_TRUE(before.ok);
    EXPECT_EQ(before.feedback[regs::kInputReason], static_cast<int>(regs::RejectReason::ReadOnly));

    errno = 0;
    EXPECT_EQ(GetParam().write(instructor.get()), -1);
    EXPECT_EQ(errno, EMBXILADD) << modbus_strerror(errno);
    EXPECT_TRUE(viewOf(student.get()) == before) << "nothing changed";
    // The same write through the robot's port is the student's and is accepted.
    EXPECT_NE(GetParam().write(student.get()), -1) << modbus_strerror(errno);
    EXPECT_FALSE(viewOf(student.get()) == before);
}

INSTANTIATE_TEST_SUITE_P(
    Writes, SimServerInstructorRefusal,
    ::testing::Values(
        StudentWrite{"Target", [](modbus_t* c) { return writeTarget(c, 10, 20, 30) ? 6 : -1; }},
        StudentWrite{"Override",
                     [](modbus_t* c) { return modbus_write_register(c, regs::kHoldOverride, 50); }},
        StudentWrite{"Effector",
                     [](modbus_t* c) { return modbus_write_bit(c, regs::kCoilEffector, 1); }},
        StudentWrite{"DigitalOutputs",
                     [](modbus_t* c) {
                         const std::uint8_t on[4] = {1, 1, 1, 1};
                         return modbus_write_bits(c, regs::kCoilDigitalOutputs, 4, on);
                     }},
        StudentWrite{"TargetWithRead",
                     [](modbus_t* c) {
                         std::uint16_t words[6];
                         setFloatAbcd(10, words);
                         setFloatAbcd(20, words + 2);
                         setFloatAbcd(30, words + 4);
                         std::uint16_t back[6];
                         return modbus_write_and_read_registers(c, regs::kHoldTarget, 6, words,
                                                                regs::kHoldTarget, 6, back);
                     }}),
    [](const ::testing::TestParamInfo<StudentWrite>& p) { return p.param.name; });

TEST(SimServerInstructor, WritesFaultsParametersAndHoldThatTheRobotsPortIsRefused) {
    SimConfig config = instructedConfig();
    config.timeFactor = 1; // real time, so that a move lasts long enough to be held
    ServerThread server(config);
    auto student = connectClient(server.port());
    auto instructor = connectClient(server.instructorPort());
    ASSERT_TRUE(student && instructor);

    // The robot's port keeps refusing the faults, as before there was an instructor port.
    errno = 0;
    EXPECT_EQ(modbus_write_register(student.get(), regs::kParFaultStalledMotor, 2), -1);
    EXPECT_EQ(errno, EMBXILADD) << modbus_strerror(errno);
    EXPECT_EQ(modbus_write_register(student.get(), regs::kParFaultDelayMs, 100), -1);

    // The instructor jams joint 2 and sets a reply delay; both read back on every port.
    ASSERT_EQ(modbus_write_register(instructor.get(), regs::kParFaultStalledMotor, 2), 1)
        << modbus_strerror(errno);
    ASSERT_EQ(modbus_write_register(instructor.get(), regs::kParFaultDelayMs, 40), 1)
        << modbus_strerror(errno);
    std::uint16_t faults[6] = {};
    ASSERT_EQ(modbus_read_registers(student.get(), regs::kParFaultDropAfter, 6, faults), 6);
    EXPECT_EQ(faults[regs::kParFaultDelayMs - regs::kParFaultDropAfter], 40);
    EXPECT_EQ(faults[regs::kParFaultStalledMotor - regs::kParFaultDropAfter], 2);
    server.inServerThread([](VirtualRobotServer& s) {
        EXPECT_EQ(s.registers().model().parameters().faults.stalledJoint, 2);
        EXPECT_EQ(s.registers().transportFaults().replyDelayMs, 40);
    });

    // A parameter (Kp of joint 1) is the instructor's to set as well as the student's.
    std::uint16_t kp[2];
    setFloatAbcd(0.75f, kp);
    ASSERT_EQ(modbus_write_registers(instructor.get(), regs::kParPid, 2, kp), 2)
        << modbus_strerror(errno);
    std::uint16_t back[2] = {};
    ASSERT_EQ(modbus_read_registers(student.get(), regs::kParPid, 2, back), 2);
    EXPECT_FLOAT_EQ(getFloatAbcd(back), 0.75f);

    // The student starts a long move; the instructor's HOLD stops it.
    ASSERT_TRUE(writeTarget(student.get(), 60, 60, 60));
    ASSERT_EQ(modbus_write_bit(instructor.get(), regs::kCoilHold, 1), 1) << modbus_strerror(errno);
    const int status = readInput(student.get(), regs::kInputStatus);
    ASSERT_GE(status, 0);
    EXPECT_NE(status & regs::kStatusHeld, 0);
    EXPECT_EQ(status & regs::kStatusReached, 0);

    // Clearing the faults: the stall and the delay go back to none.
    const std::uint16_t none[3] = {0, 0, 0};
    ASSERT_EQ(modbus_write_registers(instructor.get(), regs::kParFaultDropAfter, 3, none), 3);
    ASSERT_EQ(modbus_write_register(instructor.get(), regs::kParFaultStalledMotor, 0), 1);
    server.inServerThread([](VirtualRobotServer& s) {
        EXPECT_EQ(s.registers().model().parameters().faults.stalledJoint, 0);
        EXPECT_EQ(s.registers().transportFaults().replyDelayMs, 0);
    });
}

TEST(SimServerInstructor, IsSparedTheTransportFaultsItSetsAndHasItsOwnCap) {
    SimConfig config = instructedConfig();
    config.maxConnections = 1;
    ServerThread server(config);
    auto student = connectClient(server.port(), 1000);
    auto instructor = connectClient(server.instructorPort(), 1000);
    ASSERT_TRUE(student && instructor) << "one each: the ports have a cap each";
    // Drop the student's connection after its next two requests.
    ASSERT_EQ(modbus_write_register(instructor.get(), regs::kParFaultDropAfter, 2), 1)
        << modbus_strerror(errno);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(readInput(instructor.get(), regs::kInputMapVersion), regs::kMapVersion)
            << "request " << i + 1 << ": the drop fault is for the students' port";
    }
    EXPECT_EQ(readInput(student.get(), regs::kInputMapVersion), regs::kMapVersion);
    EXPECT_EQ(readInput(student.get(), regs::kInputMapVersion), regs::kMapVersion);
    EXPECT_EQ(readInput(student.get(), regs::kInputMapVersion), -1) << "request 3 is dropped";
    const int second = rawConnect(server.instructorPort());
    ASSERT_GE(second, 0);
    EXPECT_TRUE(closedByPeer(second, 3000)) << "beyond the instructor port's own cap";
    ::close(second);
}

TEST(SimServerInstructor, StopClosesTheInstructorPortToo) {
    VirtualRobotServer server(testConfig());
    ASSERT_TRUE(server.listen(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_EQ(server.instructorPort(), 0);
    ASSERT_TRUE(server.listenInstructor(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_NE(server.instructorPort(), 0);
    VirtualRobotServer other(testConfig());
    ASSERT_TRUE(other.listen(QHostAddress(QHostAddress::LocalHost), 0));
    EXPECT_FALSE(
        other.listenInstructor(QHostAddress(QHostAddress::LocalHost), server.serverPort()));
    server.stop();
    EXPECT_EQ(server.instructorPort(), 0);
}

} // namespace
