#include <cmath>
#include <functional>
#include <initializer_list>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSet>
#include <QStringList>

#include <deltalab/sim/scene_presets.h>
#include <deltalab/sim/sim_config.h>

namespace deltalab::sim {

namespace {

std::size_t idx(int i) {
    return static_cast<std::size_t>(i);
}

/// Reads one JSON object's keys into a config, collecting the first error with its path.
class Reader {
public:
    QString error;

    bool failed() const { return !error.isEmpty(); }

    void fail(const QString& path, const QString& what) {
        if (error.isEmpty()) {
            error = path + ": " + what;
        }
    }

    /// Refuses keys that are not in `known`.
    void checkKeys(const QJsonObject& o, const QString& path, const QStringList& known) {
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!known.contains(it.key())) {
                fail(path.isEmpty() ? it.key() : path + "." + it.key(),
                     "unknown key (expected one of: " + known.join(", ") + ")");
            }
        }
    }

    void number(const QJsonObject& o, const QString& path, const char* key, double* out) {
        if (!o.contains(key)) {
            return;
        }
        const QJsonValue v = o.value(key);
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            fail(path + "." + key, "expected a number");
            return;
        }
        *out = v.toDouble();
    }

    /// number() for each key, into the out at the same place (as many outs as keys).
    void numbers(const QJsonObject& o, const QString& path, std::initializer_list<const char*> keys,
                 std::initializer_list<double*> outs) {
        Q_ASSERT(keys.size() == outs.size());
        auto out = outs.begin();
        for (const char* key : keys) {
            number(o, path, key, *out++);
        }
    }

    void integer(const QJsonObject& o, const QString& path, const char* key, int* out, int lo,
                 int hi) {
        double v = *out;
        number(o, path, key, &v);
        if (failed()) {
            return;
        }
        if (v != std::floor(v) || v < lo || v > hi) {
            fail(path + "." + key,
                 QString("expected a whole number from %1 to %2").arg(lo).arg(hi));
            return;
        }
        *out = static_cast<int>(v);
    }

    void boolean(const QJsonObject& o, const QString& path, const char* key, bool* out) {
        if (!o.contains(key)) {
            return;
        }
        if (!o.value(key).isBool()) {
            fail(path + "." + key, "expected true or false");
            return;
        }
        *out = o.value(key).toBool();
    }

    /// A number for all three joints, or an array of three.
    void perJoint(const QJsonObject& o, const QString& path, const char* key,
                  const std::function<void(int, double)>& set) {
        if (!o.contains(key)) {
            return;
        }
        const QJsonValue v = o.value(key);
        if (v.isDouble()) {
            for (int k = 0; k < 3; ++k) {
                set(k, v.toDouble());
            }
            return;
        }
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 3) {
            fail(path + "." + key, "expected a number or an array of 3 numbers");
            return;
        }
        for (int k = 0; k < 3; ++k) {
            if (!a.at(k).isDouble()) {
                fail(path + "." + key, "expected a number or an array of 3 numbers");
                return;
            }
            set(k, a.at(k).toDouble());
        }
    }

    /// `key` as one object for the three joints, or an array of three objects (one per joint):
    /// `read(object, path, k)` for each joint k (0-based). `one` names the single object in a
    /// complaint.
    void perJointObject(const QJsonObject& o, const char* key, const char* one,
                        const std::function<void(const QJsonObject&, const QString&, int)>& read) {
        const QJsonValue v = o.value(key);
        if (v.isArray()) {
            const QJsonArray a = v.toArray();
            if (a.size() != 3) {
                fail(key, QString("expected %1 or an array of 3 of them").arg(one));
            }
            for (int k = 0; k < 3 && k < a.size(); ++k) {
                read(a.at(k).toObject(), QString("%1[%2]").arg(key).arg(k), k);
            }
        } else if (v.isObject()) {
            for (int k = 0; k < 3; ++k) {
                read(v.toObject(), key, k);
            }
        } else if (!v.isUndefined()) {
            fail(key, "expected an object or an array");
        }
    }

    QJsonObject object(const QJsonObject& o, const char* key) {
        const QJsonValue v = o.value(key);
        if (!v.isUndefined() && !v.isObject()) {
            fail(key, "expected an object");
        }
        return v.toObject();
    }
};

void readServer(Reader& r, const QJsonObject& o, SimConfig* c) {
    r.checkKeys(o, "server",
                {"bind", "port", "observerPort", "instructorPort", "unit", "speed", "instant",
                 "maxConnections", "frameTimeoutMs", "idleTimeoutMs", "firstRequestTimeoutMs",
                 "unreadTimeoutMs", "wordOrder", "robots"});
    if (o.contains("bind")) {
        const QHostAddress a(o.value("bind").toString());
        if (a.isNull()) {
            r.fail("server.bind", "expected an IP address such as \"127.0.0.1\"");
        }
        c->bind = a;
    }
    int port = c->port;
    r.integer(o, "server", "port", &port, 0, 65535);
    c->port = static_cast<std::uint16_t>(port);
    for (auto [key, field] : {std::pair{"observerPort", &c->observerPort},
                              std::pair{"instructorPort", &c->instructorPort}}) {
        if (o.contains(key)) {
            int value = 0;
            r.integer(o, "server", key, &value, 0, 65535);
            *field = static_cast<std::uint16_t>(value);
        }
    }
    int unit = c->unitId;
    r.integer(o, "server", "unit", &unit, 1, 247);
    c->unitId = static_cast<std::uint8_t>(unit);
    double speed = c->timeFactor;
    r.number(o, "server", "speed", &speed);
    if (!(speed > 0) || speed > 1000) {
        r.fail("server.speed", "expected a time factor above 0 and at most 1000");
    }
    c->timeFactor = speed;
    bool instant = false;
    r.boolean(o, "server", "instant", &instant);
    if (instant) {
        c->timeFactor = 0;
    }
    r.integer(o, "server", "maxConnections", &c->maxConnections, 1, 1024);
    r.integer(o, "server", "robots", &c->robots, 1, kMaxRobots);
    r.integer(o, "server", "frameTimeoutMs", &c->frameTimeoutMs, 1, kMaxStreamTimeoutMs);
    r.integer(o, "server", "idleTimeoutMs", &c->idleTimeoutMs, 0, kMaxIdleTimeoutMs);
    r.integer(o, "server", "firstRequestTimeoutMs", &c->firstRequestTimeoutMs, 0,
              kMaxStreamTimeoutMs);
    r.integer(o, "server", "unreadTimeoutMs", &c->unreadTimeoutMs, 1, kMaxStreamTimeoutMs);
    if (o.contains("wordOrder")) {
        const auto order =
            core::regs::wordOrderNamed(o.value("wordOrder").toString().toStdString());
        if (order) {
            c->wordOrder = *order;
        } else {
            r.fail("server.wordOrder",
                   QStringLiteral("expected %1").arg(core::regs::kWordOrderChoices));
        }
    }
}

/// An array of parts ({"name", "x", "y", "z", "radius", "height", "mass"}), replacing `out`.
void readParts(Reader& r, const QJsonValue& value, const QString& path,
               std::vector<TableObject>* out) {
    if (!value.isArray()) {
        r.fail(path, "expected an array of {\"x\",\"y\",\"z\",\"radius\"}");
    }
    out->clear();
    const QJsonArray a = value.toArray();
    for (int i = 0; i < a.size(); ++i) {
        const QString at = QString("%1[%2]").arg(path).arg(i);
        const QJsonObject o = a.at(i).toObject();
        r.checkKeys(o, at, {"name", "x", "y", "z", "radius", "height", "mass"});
        TableObject t;
        t.name = o.value("name").toString(QString("object %1").arg(i + 1)).toStdString();
        for (const char* key : {"x", "y", "z"}) {
            if (!o.contains(key)) {
                r.fail(at + "." + key, "missing");
            }
        }
        r.numbers(o, at, {"x", "y", "z", "radius", "height", "mass"},
                  {&t.x, &t.y, &t.z, &t.radius, &t.height, &t.massKg});
        out->push_back(t);
    }
}

/// A point in the xy plane: an array of two numbers [mm].
void readXy(Reader& r, const QJsonObject& o, const QString& path, const char* key, double* x,
            double* y) {
    if (!o.contains(key)) {
        return;
    }
    const QJsonArray a = o.value(key).toArray();
    if (!o.value(key).isArray() || a.size() != 2 || !a.at(0).isDouble() || !a.at(1).isDouble()) {
        r.fail(path + "." + key, "expected [x, y] in mm");
        return;
    }
    *x = a.at(0).toDouble();
    *y = a.at(1).toDouble();
}

/// scene.`key`: an object (the thing is there, with these values) or false (it is not).
QJsonObject presentOrNone(Reader& r, const QJsonObject& scene, const char* key, bool* present) {
    const QJsonValue v = scene.value(key);
    if (!v.isObject() && !v.isBool()) {
        r.fail(QString("scene.") + key, "expected an object, or false for none");
    }
    *present = !(v.isBool() && !v.toBool());
    return v.toObject();
}

/// "scene": a preset by name, then what the file says about the floor, the table, the bins,
/// the belt and the parts (docs/register-map.md, the configuration file).
void readScene(Reader& r, const QJsonObject& root, RobotParameters* p) {
    const QJsonObject o = r.object(root, "scene");
    r.checkKeys(o, "scene", {"preset", "floor", "table", "bins", "belt", "parts"});
    if (o.contains("preset")) {
        const std::optional<ScenePreset> preset =
            scenePreset(o.value("preset").toString().toStdString());
        if (!preset) {
            r.fail("scene.preset", "expected \"table\", \"conveyor\" or \"empty\"");
            return;
        }
        p->scene = preset->scene;
        p->objects = preset->parts;
    }
    core::CellScene& s = p->scene;
    r.number(o, "scene", "floor", &s.floorZMm);
    if (o.contains("table")) {
        const QJsonObject t = presentOrNone(r, o, "table", &s.table.present);
        r.checkKeys(t, "scene.table", {"xMin", "xMax", "yMin", "yMax", "top"});
        r.numbers(
            t, "scene.table", {"xMin", "xMax", "yMin", "yMax", "top"},
            {&s.table.xMinMm, &s.table.xMaxMm, &s.table.yMinMm, &s.table.yMaxMm, &s.table.topZMm});
    }
    if (o.contains("bins")) {
        if (!o.value("bins").isArray()) {
            r.fail("scene.bins", "expected an array of bins");
        }
        s.bins.clear();
        const QJsonArray a = o.value("bins").toArray();
        for (int i = 0; i < a.size(); ++i) {
            const QString at = QString("scene.bins[%1]").arg(i);
            const QJsonObject b = a.at(i).toObject();
            r.checkKeys(b, at, {"name", "x", "y", "width", "depth", "floor", "rim", "wall"});
            core::CellBin bin;
            bin.name = b.value("name").toString(QString("bin %1").arg(i + 1)).toStdString();
            r.numbers(b, at, {"x", "y", "width", "depth", "floor", "rim", "wall"},
                      {&bin.xMm, &bin.yMm, &bin.widthMm, &bin.depthMm, &bin.floorZMm, &bin.rimZMm,
                       &bin.wallMm});
            s.bins.push_back(bin);
        }
    }
    if (o.contains("belt")) {
        const QJsonObject b = presentOrNone(r, o, "belt", &s.belt.present);
        const QString at = "scene.belt";
        r.checkKeys(b, at,
                    {"start", "end", "width", "top", "speed", "runOutput", "interval", "parts",
                     "partRadius", "partHeight", "partMass", "eyeAt", "eyeInput"});
        core::CellBelt& belt = s.belt;
        readXy(r, b, at, "start", &belt.startXMm, &belt.startYMm);
        readXy(r, b, at, "end", &belt.endXMm, &belt.endYMm);
        r.number(b, at, "width", &belt.widthMm);
        r.number(b, at, "top", &belt.topZMm);
        r.number(b, at, "speed", &belt.speedMmPerS);
        r.integer(b, at, "runOutput", &belt.runOutput, 1, core::regs::kDigitalOutputCount);
        r.number(b, at, "interval", &belt.partIntervalS);
        r.integer(b, at, "parts", &belt.partCount, 0, 1000);
        r.number(b, at, "partRadius", &belt.partRadiusMm);
        r.number(b, at, "partHeight", &belt.partHeightMm);
        r.number(b, at, "partMass", &belt.partMassKg);
        r.number(b, at, "eyeAt", &belt.eyeAtMm);
        r.integer(b, at, "eyeInput", &belt.eyeInput, 1, core::regs::kDigitalInputCount);
    }
    if (o.contains("parts")) {
        readParts(r, o.value("parts"), "scene.parts", &p->objects);
    }
}

void readRobot(Reader& r, const QJsonObject& root, SimConfig* c) {
    RobotParameters& p = c->robot;
    const QJsonObject g = r.object(root, "geometry");
    r.checkKeys(g, "geometry", {"f", "e", "rf", "re"});
    r.number(g, "geometry", "f", &p.geometry.f);
    r.number(g, "geometry", "e", &p.geometry.e);
    r.number(g, "geometry", "rf", &p.geometry.rf);
    r.number(g, "geometry", "re", &p.geometry.re);

    if (root.value("limits").isArray()) {
        const QJsonArray a = root.value("limits").toArray();
        if (a.size() != 3) {
            r.fail("limits", "expected {\"min\":…,\"max\":…} or an array of 3 of them");
        }
        for (int k = 0; k < 3 && k < a.size(); ++k) {
            const QJsonObject l = a.at(k).toObject();
            const QString path = QString("limits[%1]").arg(k);
            r.checkKeys(l, path, {"min", "max"});
            r.number(l, path, "min", &p.geometry.limits[idx(k)].minDeg);
            r.number(l, path, "max", &p.geometry.limits[idx(k)].maxDeg);
        }
    } else {
        const QJsonObject l = r.object(root, "limits");
        r.checkKeys(l, "limits", {"min", "max"});
        double lo = p.geometry.limits[0].minDeg;
        double hi = p.geometry.limits[0].maxDeg;
        r.number(l, "limits", "min", &lo);
        r.number(l, "limits", "max", &hi);
        if (l.contains("min") || l.contains("max")) {
            for (auto& lim : p.geometry.limits) {
                lim.minDeg = l.contains("min") ? lo : lim.minDeg;
                lim.maxDeg = l.contains("max") ? hi : lim.maxDeg;
            }
        }
    }

    // "motor": one object for every joint's motor, or an array of three, one per joint.
    auto readMotor = [&](const QJsonObject& o, const QString& path, int k) {
        MotorParameters* motor = &p.motors[idx(k)];
        r.checkKeys(o, path,
                    {"inertia", "km", "kt", "inductance", "resistance", "maxTorque", "voltage",
                     "friction", "gearRatio"});
        r.number(o, path, "inertia", &motor->inertia);
        r.number(o, path, "km", &motor->km);
        r.number(o, path, "kt", &motor->kt);
        r.number(o, path, "inductance", &motor->inductance);
        r.number(o, path, "resistance", &motor->resistance);
        r.number(o, path, "maxTorque", &motor->maxTorque);
        r.number(o, path, "voltage", &motor->voltage);
        r.number(o, path, "friction", &motor->friction);
        r.number(o, path, "gearRatio", &motor->gearRatio);
    };
    r.perJointObject(root, "motor", "one motor's object", readMotor);

    auto readGains = [&](const QJsonObject& o, const QString& path, int k) {
        PidGains* gains = &p.pid[idx(k)];
        r.checkKeys(o, path, {"kp", "ki", "kd"});
        r.number(o, path, "kp", &gains->kp);
        r.number(o, path, "ki", &gains->ki);
        r.number(o, path, "kd", &gains->kd);
    };
    r.perJointObject(root, "pid", "{\"kp\",\"ki\",\"kd\"}", readGains);

    const QJsonObject masses = r.object(root, "masses");
    r.checkKeys(masses, "masses", {"upperArm", "forearm", "platform"});
    r.perJoint(masses, "masses", "upperArm",
               [&](int k, double v) { p.masses.upperArm[idx(k)] = v; });
    r.perJoint(masses, "masses", "forearm", [&](int k, double v) { p.masses.forearm[idx(k)] = v; });
    r.number(masses, "masses", "platform", &p.masses.platform);

    const QJsonObject motion = r.object(root, "motion");
    r.checkKeys(motion, "motion",
                {"defaultSpeed", "acceleration", "tolerance", "settleSpeed", "settleTime",
                 "followingError", "gravity", "driveEnable"});
    r.perJoint(motion, "motion", "defaultSpeed",
               [&](int k, double v) { p.motion.defaultSpeedDegPerS[idx(k)] = v; });
    r.perJoint(motion, "motion", "acceleration",
               [&](int k, double v) { p.motion.accelerationDegPerS2[idx(k)] = v; });
    r.number(motion, "motion", "tolerance", &p.motion.toleranceDeg);
    r.number(motion, "motion", "settleSpeed", &p.motion.settleSpeedDegPerS);
    r.number(motion, "motion", "settleTime", &p.motion.settleTimeS);
    r.number(motion, "motion", "followingError", &p.motion.followingErrorDeg);
    r.boolean(motion, "motion", "gravity", &p.gravity);
    int mask = p.driveEnableMask;
    r.integer(motion, "motion", "driveEnable", &mask, 0, 7);
    p.driveEnableMask = static_cast<std::uint16_t>(mask);

    const QJsonObject sensor = r.object(root, "sensor");
    r.checkKeys(sensor, "sensor", {"range"});
    r.number(sensor, "sensor", "range", &p.sensorRangeMm);

    if (root.contains("objects")) {
        readParts(r, root.value("objects"), "objects", &p.objects);
    }
    readScene(r, root, &p);

    const QJsonObject inputs = r.object(root, "inputs");
    r.checkKeys(inputs, "inputs", {"loopback", "values"});
    r.boolean(inputs, "inputs", "loopback", &p.inputLoopback);
    if (inputs.contains("values")) {
        const QJsonArray a = inputs.value("values").toArray();
        if (a.size() != 16) {
            r.fail("inputs.values", "expected an array of 16 booleans (DI[1]…DI[16])");
        }
        for (int i = 0; i < 16 && i < a.size(); ++i) {
            p.digitalInputs[idx(i)] = a.at(i).toBool();
        }
    }
}

void readFaults(Reader& r, const QJsonObject& o, SimConfig* c) {
    r.checkKeys(o, "faults",
                {"dropAfterRequests", "replyDelayMs", "exceptionFraction", "exceptionCode",
                 "stallMotor", "encoderNoise", "stuckSensor", "seed"});
    int drop = c->transport.dropAfterRequests;
    r.integer(o, "faults", "dropAfterRequests", &drop, 0, 65535);
    c->transport.dropAfterRequests = static_cast<std::uint16_t>(drop);
    int delay = c->transport.replyDelayMs;
    r.integer(o, "faults", "replyDelayMs", &delay, 0, 60000);
    c->transport.replyDelayMs = static_cast<std::uint16_t>(delay);
    r.number(o, "faults", "exceptionFraction", &c->transport.exceptionFraction);
    if (c->transport.exceptionFraction < 0 || c->transport.exceptionFraction > 1) {
        r.fail("faults.exceptionFraction", "expected a fraction from 0 to 1");
    }
    int code = c->transport.exceptionCode;
    r.integer(o, "faults", "exceptionCode", &code, 1, 255);
    c->transport.exceptionCode = static_cast<std::uint8_t>(code);
    r.integer(o, "faults", "stallMotor", &c->robot.faults.stalledJoint, 0, 3);
    r.number(o, "faults", "encoderNoise", &c->robot.faults.encoderNoiseDeg);
    if (o.contains("stuckSensor")) {
        const QString s = o.value("stuckSensor").toString();
        if (s == "none") {
            c->robot.faults.stuckSensor = ModelFaults::StuckSensor::None;
        } else if (s == "off") {
            c->robot.faults.stuckSensor = ModelFaults::StuckSensor::StuckOff;
        } else if (s == "on") {
            c->robot.faults.stuckSensor = ModelFaults::StuckSensor::StuckOn;
        } else {
            r.fail("faults.stuckSensor", "expected \"none\", \"off\" or \"on\"");
        }
    }
    if (o.contains("seed")) {
        int seed = 0;
        r.integer(o, "faults", "seed", &seed, 0, 2147483647);
        c->robot.faults.seed = static_cast<std::uint64_t>(seed);
        c->transport.seed = static_cast<std::uint64_t>(seed);
    }
}

/// 1-based line and column of a byte offset, for parse errors.
QString lineColumn(const QByteArray& json, int offset) {
    int line = 1;
    int column = 1;
    for (int i = 0; i < offset && i < json.size(); ++i) {
        if (json.at(i) == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QString("%1:%2").arg(line).arg(column);
}

} // namespace

SimConfig SimConfig::labDefaults() {
    SimConfig c;
    // One part on the table, under the effector's reach, for the sensor to find.
    TableObject part;
    part.name = "part";
    part.x = 0;
    part.y = 0;
    part.z = -230;
    part.radius = 20;
    c.robot.objects.push_back(part);
    return c;
}

SimConfigResult parseSimConfig(const QByteArray& json, const QString& name, const SimConfig& base) {
    SimConfigResult result;
    result.config = base;
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        result.error =
            name + ":" + lineColumn(json, parseError.offset) + ": " + parseError.errorString();
        return result;
    }
    if (!doc.isObject()) {
        result.error = name + ": the top level must be a JSON object";
        return result;
    }
    const QJsonObject root = doc.object();
    Reader r;
    r.checkKeys(root, QString(),
                {"server", "geometry", "limits", "motor", "pid", "masses", "motion", "sensor",
                 "objects", "scene", "inputs", "faults"});
    readServer(r, r.object(root, "server"), &result.config);
    readRobot(r, root, &result.config);
    readFaults(r, r.object(root, "faults"), &result.config);
    if (r.failed()) {
        result.error = name + ": " + r.error;
        return result;
    }
    const ParameterCheck check = validateParameters(result.config.robot);
    if (!check.ok()) {
        result.error = name + ": " + QString::fromStdString(check.describe());
    }
    return result;
}

SimConfigResult loadSimConfig(const QString& path, const SimConfig& base) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        SimConfigResult result;
        result.config = base;
        result.error = path + ": cannot open: " + file.errorString();
        return result;
    }
    return parseSimConfig(file.readAll(), path, base);
}

} // namespace deltalab::sim
