#pragma once

/// FaultProxy: a Modbus TCP man in the middle for fault campaigns, on 127.0.0.1 only.
///
/// It listens on a free loopback port and relays every client connection to a real server
/// (deltasim, a VirtualRobotServer) on another loopback port, one upstream connection per
/// client. It parses MBAP frames in both directions: every request a client sends is recorded
/// (requests()) before anything else happens to it, and a hook may look at it first and arm a
/// fault for that very request. Faults, switchable at any time:
///
/// - kill() / restart(): every connection dropped and the port closed (new clients are
///   refused), then listening again on the same port — "killed", "restarted";
/// - setReplyDelay(): every reply held back this long — "slowed";
/// - armFault(): the next `count` requests (every kind, or only target writes) get
///   - an exception reply made up by the proxy (the request never reaches the server),
///   - half of the server's reply (at least its MBAP header and function code) and then nothing
///     more on that connection (the proxy keeps swallowing the server's bytes until the client
///     gives up and closes), or half and a close,
///   - the reply in an oversized MBAP frame (length field 300, padded: more than a Modbus ADU
///     may hold), or the reply followed by trailing garbage bytes.
///
/// Threading: lives in the thread that creates it (the test's main thread) and is driven by its
/// event loop; the client under test talks to it from anywhere (a RobotLink worker thread, a
/// deltactl process). Never blocks.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QVector>

namespace deltalab::test {

class FaultProxy : public QObject {
    Q_OBJECT
public:
    /// What the proxy does to a request (and its reply) while a fault is armed.
    enum class Fault {
        None,
        Exception,        ///< answer with Modbus exception `code`; nothing reaches the server
        Truncate,         ///< half of the reply, then nothing on this connection
        TruncateAndClose, ///< half of the reply, then the connection is closed
        Oversized,        ///< the reply in a frame whose MBAP length field says 300
        TrailingGarbage,  ///< the reply followed by 7 bytes that are no frame
    };

    /// One request frame a client sent, as the proxy saw it.
    struct Request {
        qint64 atMs = 0;    ///< when it arrived [ms since the proxy was created]
        int connection = 0; ///< 1-based number of the client connection
        quint16 transaction = 0;
        quint8 unit = 0;
        int functionCode = 0;       ///< -1 for a frame that is no Modbus request (bad MBAP)
        int address = -1;           ///< start address (FC 01–06, 15, 16), else -1
        int count = 0;              ///< quantity (FC 01–04, 15, 16), 1 for FC 05/06
        QVector<quint16> registers; ///< values written (FC 06, 16; FC 05: 0xFF00 or 0)
        Fault fault = Fault::None;  ///< what the proxy did to it
        bool forwarded = false;     ///< it reached the server
        /// The function code of the server's reply as handed to the client while it was still
        /// connected (with 0x80 for an exception); 0 while none was.
        int replyFunctionCode = 0;
    };

    /// Called for every request, after it was recorded and before its fate is decided: the hook
    /// may arm a fault (it then applies to this request), kill the proxy, and so on.
    using RequestHook = std::function<void(const Request&)>;

    /// Relays to 127.0.0.1:`upstreamPort`.
    explicit FaultProxy(quint16 upstreamPort, QObject* parent = nullptr);
    ~FaultProxy() override;

    /// Listens on a free port of 127.0.0.1; false (see errorString()) when it cannot.
    bool listen();
    quint16 port() const { return m_port; }
    QString errorString() const { return m_error; }

    /// Drops every connection and closes the port: new clients are refused.
    void kill();
    /// Listens again on the same port; false when the port was taken meanwhile.
    bool restart();
    bool killed() const { return m_killed; }

    /// Every reply from now on is held back this long [ms]; 0 = none.
    void setReplyDelay(int milliseconds) { m_delayMs = milliseconds; }

    /// The next `count` requests get `fault` (only FC16 writes covering holding 0–5 when
    /// `targetsOnly`). `exceptionCode` is for Fault::Exception.
    void armFault(Fault fault, int count = 1, bool targetsOnly = false, int exceptionCode = 4);
    /// Faults still armed.
    int armedCount() const { return m_armedCount; }

    void setRequestHook(RequestHook hook) { m_hook = std::move(hook); }

    const std::vector<Request>& requests() const { return m_requests; }
    /// Client connections accepted so far.
    int connectionsAccepted() const { return m_connections; }
    /// Frames relayed server → client so far (whole, unchanged or not).
    int repliesRelayed() const { return m_replies; }
    qint64 elapsedMs() const { return m_clock.elapsed(); }

    /// A target write: FC16 covering holding registers 0–5 (docs/design.md §4 move command).
    static bool isTargetWrite(const Request& r);
    /// A request writing any of holding registers 0–13 (the move block) in any other way.
    static bool touchesMoveBlockOtherwise(const Request& r);

private:
    struct Pair {
        int number = 0;
        QPointer<QTcpSocket> client;
        QPointer<QTcpSocket> server;
        QByteArray fromClient;
        QByteArray fromServer;
        QByteArray toServerBacklog;           ///< client bytes until the upstream connection is up
        std::map<quint16, Fault> replyFaults; ///< transaction → fault for its reply
        std::map<quint16, std::size_t> forwarded; ///< transaction → index in requests()
        bool mute = false; ///< after a Truncate: nothing more goes to the client
    };

    void onNewConnection();
    void onClientData(const std::shared_ptr<Pair>& pair);
    void onServerData(const std::shared_ptr<Pair>& pair);
    void handleRequest(const std::shared_ptr<Pair>& pair, const QByteArray& frame);
    /// `requestIndex`: the request (in requests()) whose unchanged reply `bytes` is, or -1.
    void sendToClient(const std::shared_ptr<Pair>& pair, const QByteArray& bytes,
                      bool closeAfter = false, std::ptrdiff_t requestIndex = -1);
    void drop(const std::shared_ptr<Pair>& pair);

    quint16 m_upstreamPort = 0;
    QTcpServer m_server;
    quint16 m_port = 0;
    QString m_error;
    bool m_killed = false;
    int m_delayMs = 0;
    Fault m_armed = Fault::None;
    int m_armedCount = 0;
    bool m_armedTargetsOnly = false;
    int m_exceptionCode = 4;
    RequestHook m_hook;
    std::vector<Request> m_requests;
    std::vector<std::shared_ptr<Pair>> m_pairs;
    int m_connections = 0;
    int m_replies = 0;
    QElapsedTimer m_clock;
};

/// Short name for messages ("truncate", "exception").
const char* toString(FaultProxy::Fault fault);

} // namespace deltalab::test
