#pragma once

/// Test helpers for talking to real servers on 127.0.0.1: a free loopback port, and a child
/// process (a pymodbus peer, deltasim, mbpoll) whose "listening on ADDR:PORT" line is awaited
/// without sleeping. Children are killed when the helper goes out of scope.

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace deltalab::test {

/// A TCP port on 127.0.0.1 that was free a moment ago.
quint16 freeLoopbackPort();

class PeerProcess {
public:
    PeerProcess() = default;
    ~PeerProcess();
    PeerProcess(const PeerProcess&) = delete;
    PeerProcess& operator=(const PeerProcess&) = delete;

    /// Starts `program args` and waits (event loop running) until a stdout line contains
    /// "listening on 127.0.0.1:PORT"; returns false on timeout or early exit (see log()).
    bool start(const QString& program, const QStringList& args,
               std::chrono::milliseconds timeout = std::chrono::seconds(15));
    /// The environment start() gives the child (the test's own by default).
    void setEnvironment(const QProcessEnvironment& environment) {
        m_process.setProcessEnvironment(environment);
    }
    /// The port from the "listening on" line, 0 before it.
    quint16 port() const { return m_port; }
    /// Waits (event loop running) until the output holds `count` lines "deltasim KIND on
    /// ADDR:PORT" (KIND: listening, observer, instructor) and returns their ports in order;
    /// fewer on timeout or exit.
    std::vector<quint16> waitForPorts(const QString& kind, int count,
                                      std::chrono::milliseconds timeout = std::chrono::seconds(15));
    /// SIGKILL and reap.
    void kill();
    bool running() const;
    /// The child's process id (0 when it is not running).
    qint64 processId() const { return m_process.processId(); }
    /// Everything the child printed so far (stdout and stderr).
    QString log();

private:
    /// Runs the event loop, reading the child's output, until `done(output)` or `timeout`
    /// or the child's exit.
    void waitForOutput(const std::function<bool(const QString&)>& done,
                       std::chrono::milliseconds timeout);

    QProcess m_process;
    QString m_output;
    quint16 m_port = 0;
};

/// Resident set size of a process [KiB] (VmRSS in /proc/PID/status); nullopt once it is gone.
std::optional<long> residentKiB(qint64 pid);

/// The test's environment for a child whose residentKiB() a test compares over time. Under
/// AddressSanitizer freed blocks wait in a quarantine (256 MiB by default) and show as RSS
/// growth of tens of MiB; this asks for a 1 MiB one, which fills during any warm-up and still
/// catches a use right after a free. Builds without ASan ignore the variable.
QProcessEnvironment memoryMeasuredEnvironment();

/// True in a build under AddressSanitizer (the test and the programs it starts are built
/// alike). There, RSS also holds the sanitizer's own per-allocation bookkeeping, which grows
/// slowly with the number of requests served even when the heap does not (LeakSanitizer
/// checks the heap at exit instead), so RSS bounds are looser.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

/// Absolute path of the pymodbus robot peer script.
QString robotPeerScript();

} // namespace deltalab::test
