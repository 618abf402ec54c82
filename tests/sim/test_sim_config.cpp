// deltasim's configuration file and command line.

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <deltalab/sim/sim_config.h>

#include "sim_options.h"

namespace {

using deltalab::sim::parseSimConfig;
using deltalab::sim::parseSimOptions;
using deltalab::sim::SimConfig;

TEST(SimConfig, FileOverridesOnlyTheKeysItHas) {
    const auto r = parseSimConfig(R"({
        "server": {"port": 0, "unit": 3, "speed": 4, "maxConnections": 5,
                   "observerPort": 1600, "instructorPort": 1700, "idleTimeoutMs": 60000},
        "geometry": {"rf": 120},
        "limits": {"min": -30},
        "pid": [{"kp": 1}, {"kp": 2}, {"kp": 3, "ki": 0}],
        "masses": {"platform": 2.5},
        "motion": {"defaultSpeed": [10, 20, 30], "acceleration": 100, "tolerance": 0.1},
        "objects": [{"name": "box", "x": 10, "y": -20, "z": -240, "radius": 15}],
        "faults": {"replyDelayMs": 50, "exceptionFraction": 0.25, "stallMotor": 3,
                   "encoderNoise": 0.01, "stuckSensor": "on", "seed": 7}
    })",
                                  "test.json");
    ASSERT_TRUE(r.ok()) << r.error.toStdString();
    const SimConfig& c = r.config;
    EXPECT_EQ(c.port, 0);
    EXPECT_EQ(c.unitId, 3);
    EXPECT_DOUBLE_EQ(c.timeFactor, 4.0);
    EXPECT_EQ(c.maxConnections, 5);
    ASSERT_TRUE(c.observerPort.has_value());
    EXPECT_EQ(*c.observerPort, 1600);
    ASSERT_TRUE(c.instructorPort.has_value());
    EXPECT_EQ(*c.instructorPort, 1700);
    EXPECT_EQ(c.idleTimeoutMs, 60000);
    EXPECT_EQ(c.frameTimeoutMs, 2000) << "untouched";
    EXPECT_DOUBLE_EQ(c.robot.geometry.rf, 120.0);
    EXPECT_DOUBLE_EQ(c.robot.geometry.f, 457.0) << "untouched keys keep their defaults";
    EXPECT_DOUBLE_EQ(c.robot.geometry.limits[2].minDeg, -30.0);
    EXPECT_DOUBLE_EQ(c.robot.geometry.limits[2].maxDeg, 89.0);
    EXPECT_DOUBLE_EQ(c.robot.pid[1].kp, 2.0);
    EXPECT_DOUBLE_EQ(c.robot.pid[2].ki, 0.0);
    EXPECT_DOUBLE_EQ(c.robot.pid[0].ki, 40.0);
    EXPECT_DOUBLE_EQ(c.robot.masses.platform, 2.5);
    EXPECT_DOUBLE_EQ(c.robot.motion.defaultSpeedDegPerS[2], 30.0);
    EXPECT_DOUBLE_EQ(c.robot.motion.accelerationDegPerS2[1], 100.0);
    ASSERT_EQ(c.robot.objects.size(), 1u);
    EXPECT_EQ(c.robot.objects[0].name, "box");
    EXPECT_DOUBLE_EQ(c.robot.objects[0].y, -20.0);
    EXPECT_EQ(c.transport.replyDelayMs, 50);
    EXPECT_DOUBLE_EQ(c.transport.exceptionFraction, 0.25);
    EXPECT_EQ(c.robot.faults.stalledJoint, 3);
    EXPECT_EQ(c.robot.faults.stuckSensor, deltalab::sim::ModelFaults::StuckSensor::StuckOn);
    EXPECT_EQ(c.robot.faults.seed, 7u);
}

TEST(SimConfig, OneMotorAndOneMassAreEveryJoints) {
    const auto r = parseSimConfig(R"({"motor": {"kt": 0.2, "voltage": 12},
                                      "masses": {"upperArm": 1.5, "forearm": 0.5}})",
                                  "test.json");
    ASSERT_TRUE(r.ok()) << r.error.toStdString();
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(r.config.robot.motors[k].kt, 0.2) << "motor " << k + 1;
        EXPECT_DOUBLE_EQ(r.config.robot.motors[k].voltage, 12.0);
        EXPECT_DOUBLE_EQ(r.config.robot.motors[k].km, 0.115) << "untouched";
        EXPECT_DOUBLE_EQ(r.config.robot.masses.upperArm[k], 1.5);
        EXPECT_DOUBLE_EQ(r.config.robot.masses.forearm[k], 0.5);
    }
}

TEST(SimConfig, EachMotorAndArmItsOwn) {
    const auto r = parseSimConfig(R"({"motor": [{}, {"voltage": 6, "gearRatio": 50}, {"kt": 0.1}],
                                      "masses": {"upperArm": [1, 2, 3], "forearm": [0.4, 0.5, 0.6]}})",
                                  "test.json");
    ASSERT_TRUE(r.ok()) << r.error.toStdString();
    const auto& p = r.config.robot;
    EXPECT_DOUBLE_EQ(p.motors[0].voltage, 10.0);
    EXPECT_DOUBLE_EQ(p.motors[1].voltage, 6.0);
    EXPECT_DOUBLE_EQ(p.motors[1].gearRatio, 50.0);
    EXPECT_DOUBLE_EQ(p.motors[2].gearRatio, 100.0);
    EXPECT_DOUBLE_EQ(p.motors[2].kt, 0.1);
    EXPECT_DOUBLE_EQ(p.masses.upperArm[2], 3.0);
    EXPECT_DOUBLE_EQ(p.masses.forearm[0], 0.4);
    EXPECT_DOUBLE_EQ(p.masses.platform, 1.0);
}

TEST(SimConfig, SceneStartsFromAPresetAndTakesTheFilesChanges) {
    const auto r = parseSimConfig(R"({"scene": {
        "preset": "table", "floor": -500,
        "table": {"top": -295},
        "bins": [{"name": "left", "x": -50, "y": 10, "width": 40, "depth": 60, "floor": -295,
                  "rim": -280}],
        "belt": {"start": [-100, 40], "end": [100, 40], "speed": 25, "parts": 2,
                 "eyeAt": 120, "eyeInput": 3},
        "parts": [{"name": "cup", "x": 30, "y": 0, "z": -275, "radius": 10, "height": 20,
                   "mass": 0.3}]
    }})",
                                  "scene.json");
    ASSERT_TRUE(r.ok()) << r.error.toStdString();
    const deltalab::core::CellScene& s = r.config.robot.scene;
    EXPECT_DOUBLE_EQ(s.floorZMm, -500.0);
    EXPECT_TRUE(s.table.present);
    EXPECT_DOUBLE_EQ(s.table.topZMm, -295.0);
    EXPECT_DOUBLE_EQ(s.table.xMaxMm, 150.0) << "the preset's";
    ASSERT_EQ(s.bins.size(), 1u);
    EXPECT_EQ(s.bins[0].name, "left");
    EXPECT_DOUBLE_EQ(s.bins[0].rimZMm, -280.0);
    EXPECT_DOUBLE_EQ(s.bins[0].wallMm, 3.0) << "a bin's default";
    EXPECT_TRUE(s.belt.present);
    EXPECT_DOUBLE_EQ(s.belt.startYMm, 40.0);
    EXPECT_DOUBLE_EQ(s.belt.speedMmPerS, 25.0);
    EXPECT_EQ(s.belt.partCount, 2);
    EXPECT_EQ(s.belt.eyeInput, 3);
    ASSERT_EQ(r.config.robot.objects.size(), 1u);
    EXPECT_EQ(r.config.robot.objects[0].name, "cup");
    EXPECT_DOUBLE_EQ(r.config.robot.objects[0].massKg, 0.3);

    const auto defaults = parseSimConfig("{}", "none.json");
    ASSERT_TRUE(defaults.ok());
    EXPECT_FALSE(defaults.config.robot.scene.table.present) << "today's cell: nothing to hit";
    EXPECT_TRUE(defaults.config.robot.scene.bins.empty());
    EXPECT_EQ(defaults.config.robot.objects.size(), 1u);
}

struct BadConfig {
    const char* name;
    const char* json;
    const char* message; ///< expected in the error
};

class SimConfigError : public ::testing::TestWithParam<BadConfig> {};

TEST_P(SimConfigError, NamesTheFileAndWhatIsWrong) {
    const auto r = parseSimConfig(GetParam().json, "lab.json");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.error.startsWith("lab.json:")) << r.error.toStdString();
    EXPECT_TRUE(r.error.contains(GetParam().message)) << r.error.toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimConfigError,
    ::testing::Values(
        BadConfig{"Syntax", "{\n  \"geometry\": {\"f\": 457,}\n}", "lab.json:2:"},
        BadConfig{"NotAnObject", "[1, 2]", "top level must be a JSON object"},
        BadConfig{"UnknownKey", R"({"geometry": {"fx": 1}})", "geometry.fx: unknown key"},
        BadConfig{"UnknownSection", R"({"robot": {}})", "robot: unknown key"},
        BadConfig{"WrongType", R"({"motor": {"km": "fast"}})", "motor.km: expected a number"},
        BadConfig{"BadGeometry", R"({"geometry": {"rf": -5}})", "rf"},
        BadConfig{"BadFraction", R"({"faults": {"exceptionFraction": 2}})",
                  "faults.exceptionFraction"},
        BadConfig{"BadStall", R"({"faults": {"stallMotor": 4}})", "faults.stallMotor"},
        BadConfig{"BadPidArray", R"({"pid": [{"kp": 1}]})", "pid"},
        BadConfig{"BadMotorArray", R"({"motor": [{"kt": 1}, {}]})",
                  "motor: expected one motor's object or an array of 3 of them"},
        BadConfig{"MotorKeyTypo", R"({"motor": [{}, {"volts": 6}, {}]})",
                  "motor[1].volts: unknown key"},
        BadConfig{"BadMotorValue", R"({"motor": [{}, {"voltage": 0}, {}]})", "Voltage, joint 2"},
        BadConfig{"BadMassArray", R"({"masses": {"forearm": [1, 2]}})",
                  "masses.forearm: expected a number or an array of 3 numbers"},
        BadConfig{"NegativeIdleTimeout", R"({"server": {"idleTimeoutMs": -1}})",
                  "server.idleTimeoutMs: expected a whole number from 0 to 86400000"},
        BadConfig{"FractionalIdleTimeout", R"({"server": {"idleTimeoutMs": 1.5}})",
                  "server.idleTimeoutMs"},
        BadConfig{"TextIdleTimeout", R"({"server": {"idleTimeoutMs": "5 min"}})",
                  "server.idleTimeoutMs: expected a number"},
        BadConfig{"ObserverPortTooBig", R"({"server": {"observerPort": 65536}})",
                  "server.observerPort: expected a whole number from 0 to 65535"},
        BadConfig{"ObserverPortNull", R"({"server": {"observerPort": null}})",
                  "server.observerPort: expected a number"},
        BadConfig{"InstructorPortTooBig", R"({"server": {"instructorPort": 70000}})",
                  "server.instructorPort: expected a whole number from 0 to 65535"},
        BadConfig{"ObserverKeyTypo", R"({"server": {"observer": 1600}})",
                  "server.observer: unknown key"},
        BadConfig{"UnreadTimeoutZero", R"({"server": {"unreadTimeoutMs": 0}})",
                  "server.unreadTimeoutMs: expected a whole number from 1 to 600000"},
        BadConfig{"FirstRequestTimeoutTooLong", R"({"server": {"firstRequestTimeoutMs": 600001}})",
                  "server.firstRequestTimeoutMs: expected a whole number from 0 to 600000"},
        BadConfig{"NoRobots", R"({"server": {"robots": 0}})",
                  "server.robots: expected a whole number from 1 to 1000"},
        BadConfig{"TooManyRobots", R"({"server": {"robots": 1001}})", "server.robots"},
        BadConfig{"UnknownPreset", R"({"scene": {"preset": "kitchen"}})",
                  "scene.preset: expected \"table\", \"conveyor\" or \"empty\""},
        BadConfig{"SceneKeyTypo", R"({"scene": {"bin": []}})", "scene.bin: unknown key"},
        BadConfig{"BeltPoint", R"({"scene": {"belt": {"start": [1]}}})",
                  "scene.belt.start: expected [x, y] in mm"},
        BadConfig{"UpsideDownBin",
                  R"({"scene": {"bins": [{"name": "b", "floor": -270, "rim": -290}]}})",
                  "scene: bin 'b' needs a positive width, depth and wall, and its rim above its "
                  "floor"},
        BadConfig{"EyeOffTheBelt", R"({"scene": {"preset": "conveyor", "belt": {"eyeAt": 400}}})",
                  "scene: the belt needs"}),
    [](const ::testing::TestParamInfo<BadConfig>& p) { return p.param.name; });

TEST(SimOptions, DefaultsAreLoopbackPort1502RealTime) {
    const auto o = parseSimOptions({});
    ASSERT_TRUE(o.ok());
    EXPECT_EQ(o.config.bind, QHostAddress(QHostAddress::LocalHost));
    EXPECT_EQ(o.config.port, 1502);
    EXPECT_EQ(o.config.unitId, 1);
    EXPECT_DOUBLE_EQ(o.config.timeFactor, 1.0);
    EXPECT_EQ(o.robots, 1);
    EXPECT_EQ(o.config.robot.objects.size(), 1u) << "one part on the table by default";
    EXPECT_FALSE(o.config.observerPort.has_value()) << "no observer port unless asked";
    EXPECT_EQ(o.config.idleTimeoutMs, 300000) << "5 min";
    EXPECT_EQ(o.config.frameTimeoutMs, 2000);
    EXPECT_EQ(o.config.firstRequestTimeoutMs, 5000);
    EXPECT_EQ(o.config.unreadTimeoutMs, 10000);
}

TEST(SimOptions, SceneFlagReplacesTheFilesScene) {
    QTemporaryDir dir;
    QFile file(dir.filePath("lab.json"));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"({"scene": {"preset": "table"}})");
    file.close();
    const auto fromFile = parseSimOptions({"--config", file.fileName()});
    ASSERT_TRUE(fromFile.ok()) << fromFile.error.toStdString();
    EXPECT_TRUE(fromFile.config.robot.scene.table.present);
    EXPECT_EQ(fromFile.config.robot.objects.size(), 3u);
    const auto conveyor = parseSimOptions({"--scene", "conveyor", "--config", file.fileName()});
    ASSERT_TRUE(conveyor.ok()) << conveyor.error.toStdString();
    EXPECT_TRUE(conveyor.config.robot.scene.belt.present);
    EXPECT_FALSE(conveyor.config.robot.scene.table.present);
    EXPECT_TRUE(conveyor.config.robot.objects.empty());
    const auto empty = parseSimOptions({"--scene", "empty"});
    ASSERT_TRUE(empty.ok());
    EXPECT_TRUE(empty.config.robot.objects.empty());
    EXPECT_TRUE(empty.config.robot.scene.bins.empty());
    EXPECT_EQ(parseSimOptions({"--scene", "garden"}).error,
              QString("--scene garden: expected table, conveyor or empty"));
}

TEST(SimOptions, StreamTimeoutsFromTheFileAndTheFlags) {
    const auto parsed = parseSimConfig(
        R"({"server": {"firstRequestTimeoutMs": 0, "unreadTimeoutMs": 750}})", "lab.json");
    ASSERT_TRUE(parsed.ok()) << parsed.error.toStdString();
    EXPECT_EQ(parsed.config.firstRequestTimeoutMs, 0) << "0 = never";
    EXPECT_EQ(parsed.config.unreadTimeoutMs, 750);
    const auto o =
        parseSimOptions({"--first-request-timeout-ms", "1200", "--unread-timeout-ms=3000"});
    ASSERT_TRUE(o.ok()) << o.error.toStdString();
    EXPECT_EQ(o.config.firstRequestTimeoutMs, 1200);
    EXPECT_EQ(o.config.unreadTimeoutMs, 3000);
    const auto bad = parseSimOptions({"--unread-timeout-ms", "0"});
    EXPECT_EQ(bad.error, QString("--unread-timeout-ms 0: expected 1 to 600000 ms"));
}

TEST(SimOptions, ObserverPortAndIdleTimeout) {
    const auto o = parseSimOptions(
        {"--port", "1502", "--observer-port", "1600", "--robots", "3", "--idle-timeout-ms", "0"});
    ASSERT_TRUE(o.ok()) << o.error.toStdString();
    ASSERT_TRUE(o.config.observerPort.has_value());
    EXPECT_EQ(*o.config.observerPort, 1600);
    EXPECT_EQ(o.config.idleTimeoutMs, 0) << "0 = never";
    const auto any = parseSimOptions({"--observer-port=0", "--idle-timeout-ms=86400000"});
    ASSERT_TRUE(any.ok()) << any.error.toStdString();
    EXPECT_EQ(any.config.observerPort, std::optional<std::uint16_t>(0)) << "0 = a free port";
    EXPECT_EQ(any.config.idleTimeoutMs, 86400000);
    // Right behind the robots' ports is fine; both on free ports too.
    EXPECT_TRUE(
        parseSimOptions({"--port", "1502", "--robots", "2", "--observer-port", "1504"}).ok());
    EXPECT_TRUE(parseSimOptions({"--port", "0", "--robots", "2", "--observer-port", "0"}).ok());
}

TEST(SimOptions, InstructorPort) {
    EXPECT_FALSE(parseSimOptions({}).config.instructorPort.has_value()) << "none unless asked";
    const auto o = parseSimOptions({"--port", "1502", "--robots", "3", "--observer-port", "1600",
                                    "--instructor-port", "1700"});
    ASSERT_TRUE(o.ok()) << o.error.toStdString();
    EXPECT_EQ(o.config.instructorPort, std::optional<std::uint16_t>(1700));
    const auto any = parseSimOptions({"--instructor-port=0"});
    EXPECT_EQ(any.config.instructorPort, std::optional<std::uint16_t>(0)) << "0 = a free port";
}

TEST(SimOptions, FlagsSetTheConfig) {
    // Parsing only, nothing binds; a loopback alias other than the default shows --bind works.
    const auto o = parseSimOptions({"--bind", "127.0.0.2",         "--port=0", "--unit",
                                    "9",      "--speed",           "2.5",      "--robots",
                                    "4",      "--max-connections", "3",        "--drop-after",
                                    "10",     "--delay-ms",        "25",       "--exception-rate",
                                    "0.1",    "--stall-motor",     "2",        "--encoder-noise",
                                    "0.05",   "--stuck-sensor",    "off",      "--word-order",
                                    "cdab"});
    ASSERT_TRUE(o.ok()) << o.error.toStdString();
    EXPECT_EQ(o.config.bind, QHostAddress(QStringLiteral("127.0.0.2")));
    EXPECT_EQ(o.config.port, 0);
    EXPECT_EQ(o.config.unitId, 9);
    EXPECT_DOUBLE_EQ(o.config.timeFactor, 2.5);
    EXPECT_EQ(o.robots, 4);
    EXPECT_EQ(o.config.maxConnections, 3);
    EXPECT_EQ(o.config.transport.dropAfterRequests, 10);
    EXPECT_EQ(o.config.transport.replyDelayMs, 25);
    EXPECT_DOUBLE_EQ(o.config.transport.exceptionFraction, 0.1);
    EXPECT_EQ(o.config.robot.faults.stalledJoint, 2);
    EXPECT_DOUBLE_EQ(o.config.robot.faults.encoderNoiseDeg, 0.05);
    EXPECT_EQ(o.config.robot.faults.stuckSensor, deltalab::sim::ModelFaults::StuckSensor::StuckOff);
    EXPECT_EQ(o.config.wordOrder, deltalab::core::regs::WordOrder::CDAB);
    EXPECT_DOUBLE_EQ(parseSimOptions({"--instant"}).config.timeFactor, 0.0);
    const auto lab = parseSimOptions({"--port", "0", "--robots", "1000", "--threads", "2"});
    ASSERT_TRUE(lab.ok()) << lab.error.toStdString();
    EXPECT_EQ(lab.robots, 1000);
    EXPECT_EQ(lab.threads, 2);
    EXPECT_EQ(parseSimOptions({}).threads, 0) << "0 = one per core";
}

struct BadArgs {
    const char* name;
    QStringList args;
    const char* message;
};

class SimOptionsError : public ::testing::TestWithParam<BadArgs> {};

TEST_P(SimOptionsError, SaysWhichArgument) {
    const auto o = parseSimOptions(GetParam().args);
    ASSERT_FALSE(o.ok());
    EXPECT_TRUE(o.error.contains(GetParam().message)) << o.error.toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimOptionsError,
    ::testing::Values(
        // A negative number is the option's value (and then judged), never an option.
        BadArgs{"NegativePort", {"--port", "-1"}, "--port -1: expected a port"},
        BadArgs{"TooManyRobots", {"--robots", "1001"}, "--robots 1001: expected 1 to 1000 robots"},
        BadArgs{"NoThreads", {"--threads", "0"}, "--threads 0: expected 1 to 256 threads"},
        BadArgs{"NegativeNoise", {"--encoder-noise", "-0.5"}, "--encoder-noise -0.5"},
        BadArgs{"NegativeSpeed", {"--speed", "-2"}, "--speed -2"},
        BadArgs{"Unknown", {"--fast"}, "unknown argument '--fast'"},
        BadArgs{"MissingValue", {"--port"}, "--port needs a value"},
        BadArgs{"BadAddress", {"--bind", "localhost:1"}, "expected an IP address"},
        BadArgs{"NegativeIdleTimeout",
                {"--idle-timeout-ms", "-1"},
                "--idle-timeout-ms -1: expected 0 (never) to 86400000 ms"},
        BadArgs{"IdleTimeoutNotANumber", {"--idle-timeout-ms", "5min"}, "--idle-timeout-ms 5min"},
        BadArgs{"IdleTimeoutTooLong", {"--idle-timeout-ms", "86400001"}, "86400000 ms"},
        BadArgs{"ObserverPortTooBig",
                {"--observer-port", "65536"},
                "--observer-port 65536: expected a port from 0 to 65535"},
        BadArgs{"ObserverPortMissing", {"--observer-port"}, "--observer-port needs a value"},
        BadArgs{"ObserverOnTheMainPort",
                {"--port", "1502", "--observer-port", "1502"},
                "--observer-port 1502: overlaps the robots' ports 1502-1502"},
        BadArgs{"ObserverInsideTheRobots",
                {"--port", "1502", "--robots", "4", "--observer-port", "1500"},
                "overlaps the robots' ports 1502-1505"},
        BadArgs{"ObserverPortsPast65535",
                {"--port", "0", "--robots", "3", "--observer-port", "65534"},
                "the observer ports would run past 65535"},
        BadArgs{"InstructorOnTheObservers",
                {"--robots", "3", "--observer-port", "1600", "--instructor-port", "1602"},
                "--instructor-port 1602: overlaps the observer ports 1600-1602"},
        BadArgs{"InstructorOnTheRobots",
                {"--port", "1502", "--instructor-port", "1502"},
                "--instructor-port 1502: overlaps the robots' ports 1502-1502"},
        BadArgs{"InstructorPortsPast65535",
                {"--port", "0", "--robots", "3", "--instructor-port", "65535"},
                "the instructor ports would run past 65535"},
        BadArgs{"MissingConfig",
                {"--config", "/nonexistent/deltasim.json"},
                "/nonexistent/deltasim.json: cannot open"}),
    [](const ::testing::TestParamInfo<BadArgs>& p) { return p.param.name; });

// A lab server's whole setup is in its file (the deltasim service reads only the file).
TEST(SimOptions, RobotsComeFromTheConfigFileAndTheFlagOverridesThem) {
    const QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("lab.json"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"({"server": {"port": 1502, "robots": 30, "observerPort": 1602}})");
    file.close();
    const auto fromFile = parseSimOptions({"--config", path});
    ASSERT_TRUE(fromFile.ok()) << fromFile.error.toStdString();
    EXPECT_EQ(fromFile.robots, 30);
    EXPECT_EQ(*fromFile.config.observerPort, 1602);
    EXPECT_EQ(parseSimOptions({"--robots", "2", "--config", path}).robots, 2);
    EXPECT_EQ(parseSimOptions({"--config", path, "--robots", "3"}).robots, 3);
    // The file's robots count in the port checks like the flag's.
    file.open(QIODevice::WriteOnly | QIODevice::Truncate);
    file.write(R"({"server": {"port": 1502, "robots": 30, "observerPort": 1520}})");
    file.close();
    EXPECT_NE(
        parseSimOptions({"--config", path}).error.indexOf("overlaps the robots' ports 1502-1531"),
        -1);
}

TEST(SimOptions, VersionIsAFlagOfItsOwn) {
    EXPECT_TRUE(parseSimOptions({"--version"}).version);
    EXPECT_FALSE(parseSimOptions({}).version);
    EXPECT_EQ(parseSimOptions({"--version=1"}).error, QStringLiteral("--version takes no value"));
}

} // namespace
