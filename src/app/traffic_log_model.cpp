#include <algorithm>

#include <QColor>
#include <QStringList>

#include <deltalab/app/traffic_log_model.h>

namespace deltalab::app {

namespace regs = core::regs;

namespace {

/// The table a function code reads or writes.
bool tableOf(int functionCode, regs::Table* table) {
    switch (functionCode) {
    case 1:
    case 5:
    case 15:
        *table = regs::Table::Coils;
        return true;
    case 2:
        *table = regs::Table::DiscreteInputs;
        return true;
    case 3:
    case 6:
    case 16:
        *table = regs::Table::HoldingRegisters;
        return true;
    case 4:
        *table = regs::Table::InputRegisters;
        return true;
    default:
        return false;
    }
}

} // namespace

TrafficLogModel::TrafficLogModel(QObject* parent)
    : QAbstractTableModel(parent) {}

void TrafficLogModel::setCapacity(int rows) {
    m_capacity = std::max(1, rows);
    const int excess = static_cast<int>(m_rows.size()) - m_capacity;
    if (excess > 0) {
        dropOldest(excess);
    }
}

int TrafficLogModel::trimBatch() const {
    return m_capacity / kTrimDivisor;
}

void TrafficLogModel::dropOldest(int count) {
    if (count <= 0) {
        return;
    }
    beginRemoveRows({}, 0, count - 1);
    m_rows.erase(m_rows.begin(), m_rows.begin() + count);
    endRemoveRows();
    m_dropped += static_cast<quint64>(count);
}

void TrafficLogModel::append(const QVector<link::TrafficEntry>& entries, regs::WordOrder order) {
    if (entries.isEmpty()) {
        return;
    }
    // A batch larger than the buffer keeps only its newest entries.
    const int fresh = static_cast<int>(std::min<qsizetype>(entries.size(), m_capacity));
    const qsizetype skipped = entries.size() - fresh;
    m_dropped += static_cast<quint64>(skipped);
    const int excess = static_cast<int>(m_rows.size()) + fresh - m_capacity;
    if (excess > 0) {
        // A whole batch at once: every removal costs the proxy and the view a pass over all
        // their rows, so a full buffer pays it once per trimBatch() entries, not per append.
        dropOldest(std::min(static_cast<int>(m_rows.size()), std::max(excess, trimBatch())));
    }
    const int first = static_cast<int>(m_rows.size());
    beginInsertRows({}, first, first + fresh - 1);
    for (qsizetype i = skipped; i < entries.size(); ++i) {
        m_rows.push_back(makeRow(entries[i], order));
    }
    endInsertRows();
}

void TrafficLogModel::clear() {
    beginResetModel();
    m_rows.clear();
    m_dropped = 0;
    endResetModel();
}

const link::TrafficEntry& TrafficLogModel::entry(int row) const {
    return m_rows.at(static_cast<std::size_t>(row)).entry;
}

TrafficLogModel::Row TrafficLogModel::makeRow(const link::TrafficEntry& e,
                                              regs::WordOrder order) const {
    Row r;
    r.entry = e;
    r.time = QString::number(static_cast<double>(e.timestampMs) / 1000.0, 'f', 3);
    r.function = QStringLiteral("%1 %2")
                     .arg(e.functionCode, 2, 10, QLatin1Char('0'))
                     .arg(functionName(e.functionCode));
    r.values = decodeValues(e, order);
    r.result = resultText(e);
    r.roundTrip = QString::number(e.roundTripMs, 'f', 3);
    return r;
}

int TrafficLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int TrafficLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TrafficLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const Row& r = m_rows[static_cast<std::size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Time:
            return r.time;
        case Function:
            return r.function;
        case Address:
            return r.entry.address;
        case Count:
            return r.entry.count;
        case Values:
            return r.values;
        case Result:
            return r.result;
        case RoundTrip:
            return r.roundTrip;
        default:
            return {};
        }
    case Qt::ToolTipRole:
        if (index.column() == Values) {
            return tr("raw: %1").arg(rawText(r.entry));
        }
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == Address || index.column() == Count || index.column() == Time ||
            index.column() == RoundTrip) {
            return QVariant(Qt::AlignRight | Qt::AlignVCenter);
        }
        return {};
    case Qt::ForegroundRole:
        if (!r.entry.ok && index.column() == Result) {
            return QColor(Qt::red).darker(130);
        }
        return {};
    case FunctionCodeRole:
        return r.entry.functionCode;
    case ErrorRole:
        return !r.entry.ok;
    case AddressRole:
        return r.entry.address;
    case CountRole:
        return r.entry.count;
    case RawRole:
        return rawText(r.entry);
    default:
        return {};
    }
}

QVariant TrafficLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case Time:
        return tr("Time [s]");
    case Function:
        return tr("Function");
    case Address:
        return tr("Address");
    case Count:
        return tr("Count");
    case Values:
        return tr("Values");
    case Result:
        return tr("Result");
    case RoundTrip:
        return tr("Round trip [ms]");
    default:
        return {};
    }
}

QString TrafficLogModel::functionName(int functionCode) {
    switch (functionCode) {
    case 1:
        return tr("Read coils");
    case 2:
        return tr("Read discrete inputs");
    case 3:
        return tr("Read holding registers");
    case 4:
        return tr("Read input registers");
    case 5:
        return tr("Write single coil");
    case 6:
        return tr("Write single register");
    case 15:
        return tr("Write multiple coils");
    case 16:
        return tr("Write multiple registers");
    default:
        return tr("function %1").arg(functionCode);
    }
}

QString TrafficLogModel::decodeValues(const link::TrafficEntry& e, regs::WordOrder order) {
    regs::Table table = regs::Table::HoldingRegisters;
    if (e.values.isEmpty() || !tableOf(e.functionCode, &table)) {
        return {};
    }
    QStringList parts;
    parts.reserve(e.values.size());
    if (table == regs::Table::Coils || table == regs::Table::DiscreteInputs) {
        // Bits in groups of eight, first address first.
        QString bits;
        for (qsizetype i = 0; i < e.values.size(); ++i) {
            if (i > 0 && i % 8 == 0) {
                parts << bits;
                bits.clear();
            }
            bits += e.values[i] != 0 ? QLatin1Char('1') : QLatin1Char('0');
        }
        parts << bits;
        return parts.join(QLatin1Char(' '));
    }
    for (qsizetype i = 0; i < e.values.size();) {
        const auto address = static_cast<std::uint16_t>(e.address + i);
        if (regs::startsFloat(table, address) && i + 1 < e.values.size()) {
            const float v = regs::decodeFloat(e.values[i], e.values[i + 1], order);
            QString s = QString::number(static_cast<double>(v), 'f', 3);
            if (s == QLatin1String("-0.000")) {
                s = QStringLiteral("0.000");
            }
            parts << s;
            i += 2;
        } else {
            parts << QString::number(e.values[i]);
            ++i;
        }
    }
    return parts.join(QLatin1Char(' '));
}

QString TrafficLogModel::resultText(const link::TrafficEntry& e) {
    if (e.ok) {
        return tr("ok");
    }
    if (e.exceptionCode != 0) {
        const QString name = link::modbusExceptionName(e.exceptionCode);
        return name.isEmpty()
                   ? tr("exception %1").arg(e.exceptionCode, 2, 10, QLatin1Char('0'))
                   : tr("exception %1: %2").arg(e.exceptionCode, 2, 10, QLatin1Char('0')).arg(name);
    }
    return e.error.isEmpty() ? tr("failed") : e.error;
}

QString TrafficLogModel::rawText(const link::TrafficEntry& e) {
    regs::Table table = regs::Table::HoldingRegisters;
    const bool bits = tableOf(e.functionCode, &table) &&
                      (table == regs::Table::Coils || table == regs::Table::DiscreteInputs);
    QStringList parts;
    parts.reserve(e.values.size());
    for (quint16 v : e.values) {
        parts << (bits ? QString::number(v != 0 ? 1 : 0)
                       : QStringLiteral("%1").arg(v, 4, 16, QLatin1Char('0')).toUpper());
    }
    return parts.join(QLatin1Char(' '));
}

} // namespace deltalab::app
