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
    QEventLoop loop;
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    QObject::connect(&m_process, &QProcess::readyRead, &loop, [&] {
        m_output += QString::fromLocal8Bit(m_process.readAll());
        const auto match = kListening.match(m_output);
        if (match.hasMatch()) {
            m_port = static_cast<quint16>(match.captured(1).toUInt());
            loop.quit();
        }
    });
    QObject::connect(&m_process, &QProcess::finished, &loop, &QEventLoop::quit);
    deadline.start(static_cast<int>(timeout.count()));
    loop.exec();
    QObject::disconnect(&m_process, nullptr, &loop, nullptr);
    return m_port != 0;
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
