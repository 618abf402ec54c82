#include "peer_process.h"

#include <QEventLoop>
#include <QFile>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTimer>

namespace deltalab::test {

quint16 freeLoopbackPort() {
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost, 0)) {
        return 0;
    }
    return probe.serverPort();
}

PeerProcess::~PeerProcess() {
    kill();
}

bool PeerProcess::start(const QString& program, const QStringList& args,
                        std::chrono::milliseconds timeout) {
    m_process.setProcessChannelMode(QProcess::MergedChannels);
    m_process.start(program, args);
    if (!m_process.waitForStarted(5000)) {
        m_output += QStringLiteral("failed to start %1: %2").arg(program, m_process.errorString());
        return false;
    }
    static const QRegularExpression kListening(
        QStringLiteral("listening on [0-9a-fA-F:.]+:(\\d+)"));
    waitForOutput(
        [this](const QString& output) {
            const auto match = kListening.match(output);
            if (match.hasMatch()) {
                m_port = static_cast<quint16>(match.captured(1).toUInt());
            }
            return match.hasMatch();
        },
        timeout);
    return m_port != 0;
}

void PeerProcess::waitForOutput(const std::function<bool(const QString&)>& done,
                                std::chrono::milliseconds timeout) {
    m_output += QString::fromLocal8Bit(m_process.readAll());
    if (done(m_output)) {
        return;
    }
    QEventLoop loop;
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    QObject::connect(&m_process, &QProcess::readyRead, &loop, [&] {
        m_output += QString::fromLocal8Bit(m_process.readAll());
        if (done(m_output)) {
            loop.quit();
        }
    });
    QObject::connect(&m_process, &QProcess::finished, &loop, &QEventLoop::quit);
    deadline.start(static_cast<int>(timeout.count()));
    loop.exec();
    QObject::disconnect(&m_process, nullptr, &loop, nullptr);
}

std::vector<quint16> PeerProcess::waitForPorts(const QString& kind, int count,
                                               std::chrono::milliseconds timeout) {
    const QRegularExpression line(
        QStringLiteral("^deltasim %1 on [0-9a-fA-F:.]+:(\\d+)$").arg(kind),
        QRegularExpression::MultilineOption);
    std::vector<quint16> ports;
    waitForOutput(
        [&](const QString& output) {
            ports.clear();
            for (auto it = line.globalMatch(output); it.hasNext();) {
                ports.push_back(static_cast<quint16>(it.next().captured(1).toUInt()));
            }
            return static_cast<int>(ports.size()) >= count;
        },
        timeout);
    return ports;
}

void PeerProcess::kill() {
    if (m_process.state() != QProcess::NotRunning) {
        m_process.kill();
        m_process.waitForFinished(5000);
    }
}

bool PeerProcess::running() const {
    return m_process.state() == QProcess::Running;
}

QString PeerProcess::log() {
    m_output += QString::fromLocal8Bit(m_process.readAll());
    return m_output;
}

std::optional<long> residentKiB(qint64 pid) {
    QFile status(QStringLiteral("/proc/%1/status").arg(pid));
    if (!status.open(QIODevice::ReadOnly)) {
        return std::nullopt;
    }
    static const QRegularExpression kVmRss(QStringLiteral("^VmRSS:\\s+(\\d+) kB"),
                                           QRegularExpression::MultilineOption);
    const auto match = kVmRss.match(QString::fromLatin1(status.readAll()));
    if (!match.hasMatch()) {
        return std::nullopt;
    }
    return match.captured(1).toLong();
}

QProcessEnvironment memoryMeasuredEnvironment() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    const QString asan = env.value(QStringLiteral("ASAN_OPTIONS"));
    env.insert(QStringLiteral("ASAN_OPTIONS"),
               (asan.isEmpty() ? QString() : asan + QLatin1Char(':')) +
                   QStringLiteral("quarantine_size_mb=1"));
    return env;
}

QString robotPeerScript() {
    return QStringLiteral(DELTALAB_ROBOT_PEER_SCRIPT);
}

} // namespace deltalab::test
