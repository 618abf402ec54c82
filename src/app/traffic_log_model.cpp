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
    case 15: *table = regs::Table::Coils; return true;
    case 2: *table = regs::Table::DiscreteInputs; return true;
    case 3:
    case 6:
    case 16: *table = regs::Table::HoldingRegisters; return true;
    case 4: *table = regs::Table::InputRegisters; return true;
    default: return false;
    }
}

} // namespace

TrafficLogModel::TrafficLogModel(QObject* parent)
    : QAbstractTableModel(parent)
    , m_rows(kDefaultCapacity) {}

void TrafficLogModel::setCapacity(int rows) {
    m_capacity = std::max(1, rows);
    const int excess = m_rows.size() - m_capacity;
    if (excess > 0) {
        dropOldest(excess);
    }
    m_rows.setCapacity(m_capacity); // the rows left all fit: none is lost
}

int TrafficLogModel::trimBatch() const {
    return m_capacity / kTrimDivisor;
}

void TrafficLogModel::dropOldest(int count) {
    if (count <= 0) {
        return;
    }
    beginRemoveRows({}, 0, count - 1);
    m_rows.removeOldest(count);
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
    const int excess = m_rows.size() + fresh - m_capacity;
    if (excess > 0) {
        // A whole batch at once: every removal costs the proxy and the view a pass over all
        // their rows, so a full buffer pays it once per trimBatch() entries, not per append.
        dropOldest(std::min(m_rows.size(), std::max(excess, trimBatch())));
    }
    const int first = m_rows.size();
    beginInsertRows({}, first, first + fresh - 1);
    for (qsizetype i = skipped; i < entries.size(); ++i) {
        m_rows.push(entries[i], order); // never full here: nothing is overwritten
    }
    endInsertRows();
}

void TrafficLogModel::clear() {
    beginResetModel();
    m_rows.clear();
    m_dropped = 0;
    endResetModel();
}

link::TrafficEntry TrafficLogModel::entry(int row) const {
    Q_ASSERT(row >= 0 && row < m_rows.size());
    return m_rows.at(row);
}

int TrafficLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : m_rows.size();
}

int TrafficLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString TrafficLogModel::displayText(const EntryView& e, int column) const {
    switch (column) {
    case Time: return QString::number(static_cast<double>(e.timestampMs) / 1000.0, 'f', 3);
    case Function:
        return QStringLiteral("%1 %2")
            .arg(e.functionCode, 2, 10, QLatin1Char('0'))
            .arg(functionName(e.functionCode));
    case Values: return decodeValues(e.functionCode, e.address, e.values, e.valueCount, e.order);
    case Result: return resultText(e.ok, e.exceptionCode, *e.error);
    case RoundTrip: return QString::number(e.roundTripMs, 'f', 3);
    default: return {};
    }
}

QVariant TrafficLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    // Made here, for the rows asked for: nothing is formatted for a row nobody looks at.
    const EntryView e = m_rows.view(index.row());
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Address: return e.address;
        case Count: return e.count;
        default: return displayText(e, index.column());
        }
    case Qt::ToolTipRole:
        if (index.column() == Values) {
            return tr("raw: %1").arg(rawText(e.functionCode, e.values, e.valueCount));
        }
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() == Address || index.column() == Count || index.column() == Time ||
            index.column() == RoundTrip) {
            return QVariant(Qt::AlignRight | Qt::AlignVCenter);
        }
        return {};
    case Qt::ForegroundRole:
        if (!e.ok && index.column() == Result) {
            return QColor(Qt::red).darker(130);
        }
        return {};
    case FunctionCodeRole: return e.functionCode;
    case ErrorRole: return !e.ok;
    case AddressRole: return e.address;
    case CountRole: return e.count;
    case RawRole: return rawText(e.functionCode, e.values, e.valueCount);
    default: return {};
    }
}

QVariant TrafficLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case Time: return tr("Time [s]");
    case Function: return tr("Function");
    case Address: return tr("Address");
    case Count: return tr("Count");
    case Values: return tr("Values");
    case Result: return tr("Result");
    case RoundTrip: return tr("Round trip [ms]");
    default: return {};
    }
}

QString TrafficLogModel::functionName(int functionCode) {
    switch (functionCode) {
    case 1: return tr("Read coils");
    case 2: return tr("Read discrete inputs");
    case 3: return tr("Read holding registers");
    case 4: return tr("Read input registers");
    case 5: return tr("Write single coil");
    case 6: return tr("Write single register");
    case 15: return tr("Write multiple coils");
    case 16: return tr("Write multiple registers");
    default: return tr("function %1").arg(functionCode);
    }
}

QString TrafficLogModel::decodeValues(const link::TrafficEntry& e, regs::WordOrder order) {
    return decodeValues(e.functionCode, e.address, e.values.constData(), e.values.size(), order);
}

QString TrafficLogModel::decodeValues(int functionCode, int address, const quint16* values,
                                      qsizetype count, regs::WordOrder order) {
    regs::Table table = regs::Table::HoldingRegisters;
    if (count == 0 || !tableOf(functionCode, &table)) {
        return {};
    }
    QStringList parts;
    parts.reserve(count);
    if (table == regs::Table::Coils || table == regs::Table::DiscreteInputs) {
        // Bits in groups of eight, first address first.
        QString bits;
        for (qsizetype i = 0; i < count; ++i) {
            if (i > 0 && i % 8 == 0) {
                parts << bits;
                bits.clear();
            }
            bits += values[i] != 0 ? QLatin1Char('1') : QLatin1Char('0');
        }
        parts << bits;
        return parts.join(QLatin1Char(' '));
    }
    for (qsizetype i = 0; i < count;) {
        const auto at = static_cast<std::uint16_t>(address + i);
        if (regs::startsFloat(table, at) && i + 1 < count) {
            const float v = regs::decodeFloat(values[i], values[i + 1], order);
            QString s = QString::number(static_cast<double>(v), 'f', 3);
            if (s == QLatin1String("-0.000")) {
                s = QStringLiteral("0.000");
            }
            parts << s;
            i += 2;
        } else {
            parts << QString::number(values[i]);
            ++i;
        }
    }
    return parts.join(QLatin1Char(' '));
}

QString TrafficLogModel::resultText(const link::TrafficEntry& e) {
    return resultText(e.ok, e.exceptionCode, e.error);
}

QString TrafficLogModel::resultText(bool ok, int exceptionCode, const QString& error) {
    if (ok) {
        return tr("ok");
    }
    if (exceptionCode != 0) {
        const QString name = link::modbusExceptionName(exceptionCode);
        return name.isEmpty()
                   ? tr("exception %1").arg(exceptionCode, 2, 10, QLatin1Char('0'))
                   : tr("exception %1: %2").arg(exceptionCode, 2, 10, QLatin1Char('0')).arg(name);
    }
    return error.isEmpty() ? tr("failed") : error;
}

QString TrafficLogModel::rawText(const link::TrafficEntry& e) {
    return rawText(e.functionCode, e.values.constData(), e.values.size());
}

QString TrafficLogModel::rawText(int functionCode, const quint16* values, qsizetype count) {
    regs::Table table = regs::Table::HoldingRegisters;
    const bool bits = tableOf(functionCode, &table) &&
                      (table == regs::Table::Coils || table == regs::Table::DiscreteInputs);
    QStringList parts;
    parts.reserve(count);
    for (qsizetype i = 0; i < count; ++i) {
        const quint16 v = values[i];
        parts << (bits ? QString::number(v != 0 ? 1 : 0)
                       : QStringLiteral("%1").arg(v, 4, 16, QLatin1Char('0')).toUpper());
    }
    return parts.join(QLatin1Char(' '));
}

} // namespace deltalab::app
