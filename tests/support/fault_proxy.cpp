#include "fault_proxy.h"

#include <algorithm>

#include <QTimer>

namespace deltalab::test {

namespace {

constexpr int kMbapHeaderBytes = 7; ///< transaction, protocol, length, unit
constexpr int kMaxMbapLength = 254; ///< unit id + the largest PDU (253 bytes)
/// The length field of an oversized reply: more than any Modbus ADU may hold.
constexpr int kOversizedLength = 300;

quint16 be16(const QByteArray& bytes, int at) {
    return static_cast<quint16>((static_cast<quint8>(bytes[at]) << 8) |
                                static_cast<quint8>(bytes[at + 1]));
}

/// Length in bytes of the whole frame at the front of `buffer`: 0 when incomplete, -1 when the
/// MBAP header is no Modbus TCP header.
int frameLength(const QByteArray& buffer) {
    if (buffer.size() < kMbapHeaderBytes) {
        return 0;
    }
    const int length = be16(buffer, 4);
    if (be16(buffer, 2) != 0 || length < 2 || length > kMaxMbapLength) {
        return -1;
    }
    const int total = 6 + length;
    return static_cast<int>(buffer.size()) >= total ? total : 0;
}

} // namespace

const char* toString(FaultProxy::Fault fault) {
    switch (fault) {
    case FaultProxy::Fault::None: return "none";
    case FaultProxy::Fault::Exception: return "exception";
    case FaultProxy::Fault::Truncate: return "truncate";
    case FaultProxy::Fault::TruncateAndClose: return "truncate and close";
    case FaultProxy::Fault::Oversized: return "oversized";
    case FaultProxy::Fault::TrailingGarbage: return "trailing garbage";
    }
    return "?";
}

FaultProxy::FaultProxy(quint16 upstreamPort, QObject* parent)
    : QObject(parent)
    , m_upstreamPort(upstreamPort) {
    m_clock.start();
    connect(&m_server, &QTcpServer::newConnection, this, &FaultProxy::onNewConnection);
}

FaultProxy::~FaultProxy() {
    const auto pairs = m_pairs;
    for (const auto& pair : pairs) {
        drop(pair);
    }
    m_server.close();
}

bool FaultProxy::listen() {
    if (!m_server.listen(QHostAddress::LocalHost, 0)) {
        m_error = m_server.errorString();
        return false;
    }
    m_port = m_server.serverPort();
    m_killed = false;
    return true;
}

void FaultProxy::kill() {
    m_killed = true;
    m_server.close();
    const auto pairs = m_pairs;
    for (const auto& pair : pairs) {
        drop(pair);
    }
}

bool FaultProxy::restart() {
    if (!m_server.isListening() && !m_server.listen(QHostAddress::LocalHost, m_port)) {
        m_error = m_server.errorString();
        return false;
    }
    m_killed = false;
    return true;
}

void FaultProxy::armFault(Fault fault, int count, bool targetsOnly, int exceptionCode) {
    m_armed = fault;
    m_armedCount = fault == Fault::None ? 0 : std::max(0, count);
    m_armedTargetsOnly = targetsOnly;
    m_exceptionCode = exceptionCode;
}

bool FaultProxy::isTargetWrite(const Request& r) {
    return r.functionCode == 16 && r.address == 0 && r.count >= 6 && r.registers.size() == r.count;
}

bool FaultProxy::touchesMoveBlockOtherwise(const Request& r) {
    constexpr int kMoveBlockEnd = 13;
    if (r.functionCode == 6 || r.functionCode == 23) {
        return r.address >= 0 && r.address <= kMoveBlockEnd;
    }
    return r.functionCode == 16 && !isTargetWrite(r) && r.address <= kMoveBlockEnd;
}

void FaultProxy::onNewConnection() {
    while (QTcpSocket* client = m_server.nextPendingConnection()) {
        if (m_killed) {
            client->abort();
            client->deleteLater();
            continue;
        }
        auto pair = std::make_shared<Pair>();
        pair->number = ++m_connections;
        pair->client = client;
        pair->server = new QTcpSocket(this);
        m_pairs.push_back(pair);
        const std::weak_ptr<Pair> weak = pair;
        connect(client, &QTcpSocket::readyRead, this, [this, weak] {
            if (auto p = weak.lock()) {
                onClientData(p);
            }
        });
        connect(client, &QTcpSocket::disconnected, this, [this, weak] {
            if (auto p = weak.lock()) {
                drop(p);
            }
        });
        connect(pair->server, &QTcpSocket::connected, this, [weak] {
            if (auto p = weak.lock(); p && p->server) {
                p->server->write(p->toServerBacklog);
                p->toServerBacklog.clear();
            }
        });
        connect(pair->server, &QTcpSocket::readyRead, this, [this, weak] {
            if (auto p = weak.lock()) {
                onServerData(p);
            }
        });
        // The server went away (killed, refused): so does the client's connection.
        connect(pair->server, &QTcpSocket::disconnected, this, [this, weak] {
            if (auto p = weak.lock()) {
                drop(p);
            }
        });
        connect(pair->server, &QTcpSocket::errorOccurred, this, [this, weak] {
            if (auto p = weak.lock()) {
                drop(p);
            }
        });
        pair->server->connectToHost(QHostAddress::LocalHost, m_upstreamPort);
    }
}

void FaultProxy::onClientData(const std::shared_ptr<Pair>& pair) {
    if (!pair->client) {
        return;
    }
    pair->fromClient += pair->client->readAll();
    for (;;) {
        const int length = frameLength(pair->fromClient);
        if (length == 0) {
            return;
        }
        if (length < 0) {
            // Not a Modbus frame: recorded as such and passed on as it is.
            Request r;
            r.atMs = m_clock.elapsed();
            r.connection = pair->number;
            r.functionCode = -1;
            r.forwarded = true;
            m_requests.push_back(r);
            const QByteArray rest = pair->fromClient;
            pair->fromClient.clear();
            if (pair->server && pair->server->state() == QAbstractSocket::ConnectedState) {
                pair->server->write(rest);
            } else {
                pair->toServerBacklog += rest;
            }
            return;
        }
        const QByteArray frame = pair->fromClient.left(length);
        pair->fromClient.remove(0, length);
        handleRequest(pair, frame);
        if (!pair->client) {
            return; // dropped by a fault or by the hook
        }
    }
}

void FaultProxy::handleRequest(const std::shared_ptr<Pair>& pair, const QByteArray& frame) {
    Request r;
    r.atMs = m_clock.elapsed();
    r.connection = pair->number;
    r.transaction = be16(frame, 0);
    r.unit = static_cast<quint8>(frame[6]);
    const QByteArray pdu = frame.mid(kMbapHeaderBytes);
    r.functionCode = static_cast<quint8>(pdu[0]);
    const auto size = pdu.size();
    switch (r.functionCode) {
    case 1:
    case 2:
    case 3:
    case 4:
    case 15:
        if (size >= 5) {
            r.address = be16(pdu, 1);
            r.count = be16(pdu, 3);
        }
        break;
    case 5:
        if (size >= 5) {
            r.address = be16(pdu, 1);
            r.count = 1;
            r.registers = {be16(pdu, 3)}; // 0xFF00 on, 0x0000 off
        }
        break;
    case 6:
        if (size >= 5) {
            r.address = be16(pdu, 1);
            r.count = 1;
            r.registers = {be16(pdu, 3)};
        }
        break;
    case 16:
        if (size >= 6) {
            r.address = be16(pdu, 1);
            r.count = be16(pdu, 3);
            for (int at = 6; at + 1 < size; at += 2) {
                r.registers.push_back(be16(pdu, at));
            }
        }
        break;
    case 23: // read/write multiple: the write half is what matters here
        if (size >= 10) {
            r.address = be16(pdu, 5);
            r.count = be16(pdu, 7);
            for (int at = 10; at + 1 < size; at += 2) {
                r.registers.push_back(be16(pdu, at));
            }
        }
        break;
    default: break;
    }
    m_requests.push_back(r);
    const std::size_t index = m_requests.size() - 1;
    if (m_hook) {
        m_hook(r);
    }
    if (!pair->client) {
        return; // the hook killed the proxy
    }
    Fault fault = Fault::None;
    if (m_armedCount > 0 && (!m_armedTargetsOnly || isTargetWrite(r))) {
        fault = m_armed;
        if (--m_armedCount == 0) {
            m_armed = Fault::None;
        }
    }
    m_requests[index].fault = fault;
    if (fault == Fault::Exception) {
        QByteArray reply = frame.left(4); // transaction, protocol
        reply.append('\0').append('\3').append(static_cast<char>(r.unit));
        reply.append(static_cast<char>(r.functionCode | 0x80));
        reply.append(static_cast<char>(m_exceptionCode));
        sendToClient(pair, reply);
        return;
    }
    m_requests[index].forwarded = true;
    pair->forwarded[r.transaction] = index;
    if (fault != Fault::None) {
        pair->replyFaults[r.transaction] = fault;
    }
    if (pair->server && pair->server->state() == QAbstractSocket::ConnectedState) {
        pair->server->write(frame);
    } else {
        pair->toServerBacklog += frame;
    }
}

void FaultProxy::onServerData(const std::shared_ptr<Pair>& pair) {
    if (!pair->server) {
        return;
    }
    pair->fromServer += pair->server->readAll();
    for (;;) {
        if (pair->mute) {
            pair->fromServer.clear(); // after a truncated reply: nothing more, ever
            return;
        }
        const int length = frameLength(pair->fromServer);
        if (length == 0) {
            return;
        }
        if (length < 0) {
            sendToClient(pair, pair->fromServer);
            pair->fromServer.clear();
            return;
        }
        QByteArray frame = pair->fromServer.left(length);
        pair->fromServer.remove(0, length);
        ++m_replies;
        const auto it = pair->replyFaults.find(be16(frame, 0));
        const Fault fault = it == pair->replyFaults.end() ? Fault::None : it->second;
        if (it != pair->replyFaults.end()) {
            pair->replyFaults.erase(it);
        }
        std::ptrdiff_t requestIndex = -1; // the request whose reply this is, when unchanged
        const auto request = pair->forwarded.find(be16(frame, 0));
        if (request != pair->forwarded.end()) {
            if (fault == Fault::None) {
                requestIndex = static_cast<std::ptrdiff_t>(request->second);
            }
            pair->forwarded.erase(request);
        }
        // Half, but never less than the MBAP header and the function code: a client that has
        // the header knows the transaction and waits for the rest (QModbusTcpClient even stops
        // its timer then, docs/design.md §9); one with less than a header only sees silence.
        const auto half =
            std::min(frame.size() - 1, std::max<qsizetype>(kMbapHeaderBytes + 1, frame.size() / 2));
        switch (fault) {
        case Fault::Truncate:
            sendToClient(pair, frame.left(half));
            pair->mute = true;
            break;
        case Fault::TruncateAndClose:
            sendToClient(pair, frame.left(half), true);
            pair->mute = true;
            break;
        case Fault::Oversized: {
            QByteArray big = frame;
            big[4] = static_cast<char>(kOversizedLength >> 8);
            big[5] = static_cast<char>(kOversizedLength & 0xff);
            big.append(QByteArray(6 + kOversizedLength - big.size(), '\0'));
            sendToClient(pair, big);
            break;
        }
        case Fault::TrailingGarbage:
            sendToClient(pair, frame + QByteArray("\xde\xad\xbe\xef\x00\x01\x02", 7));
            break;
        default: sendToClient(pair, frame, false, requestIndex); break;
        }
    }
}

void FaultProxy::sendToClient(const std::shared_ptr<Pair>& pair, const QByteArray& bytes,
                              bool closeAfter, std::ptrdiff_t requestIndex) {
    const std::weak_ptr<Pair> weak = pair;
    auto send = [this, weak, bytes, closeAfter, requestIndex] {
        auto p = weak.lock();
        if (!p || !p->client || p->client->state() != QAbstractSocket::ConnectedState) {
            return;
        }
        p->client->write(bytes);
        if (requestIndex >= 0) {
            m_requests[static_cast<std::size_t>(requestIndex)].replyFunctionCode =
                static_cast<quint8>(bytes[7]);
        }
        if (closeAfter) {
            p->client->flush();
            drop(p);
        }
    };
    if (m_delayMs > 0) {
        QTimer::singleShot(m_delayMs, this, send);
    } else {
        send();
    }
}

void FaultProxy::drop(const std::shared_ptr<Pair>& pair) {
    const auto it = std::find(m_pairs.begin(), m_pairs.end(), pair);
    if (it == m_pairs.end()) {
        return;
    }
    m_pairs.erase(it);
    for (QPointer<QTcpSocket>* socket : {&pair->client, &pair->server}) {
        if (QTcpSocket* s = *socket) {
            s->disconnect(this);
            *socket = nullptr;
            // A graceful close for the client when its last bytes are still queued.
            if (s->state() == QAbstractSocket::ConnectedState && s->bytesToWrite() > 0) {
                s->disconnectFromHost();
            } else {
                s->abort();
            }
            s->deleteLater();
        }
    }
}

} // namespace deltalab::test
