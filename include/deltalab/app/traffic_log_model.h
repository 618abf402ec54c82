#pragma once

/// TrafficLogModel: the Modbus requests and replies the RobotLink reported (link::TrafficEntry),
/// as a table for the Traffic log window — time, function, address, count, values decoded,
/// result, round-trip time. A bounded buffer: it never holds more than capacity() rows; when an
/// append would overflow it, the oldest rows go, at least trimBatch() of them at once (so a
/// full buffer holds between capacity() − trimBatch() and capacity() rows).
///
/// Values are decoded once, when an entry is appended, in the word order it was sent with:
/// registers that are float pairs in the register map (core::regs::startsFloat — targets,
/// speeds, actuals, x,y,z, the float parameters) as floats with 3 significant decimals, other
/// registers as unsigned words, coils and discrete inputs as bits. The raw words stay available
/// (RawRole, the tooltip and the CSV).
///
/// Cheap at high rates: rows are appended in batches (one beginInsertRows per batch) and
/// data() only picks precomputed strings.
///
/// Threading: GUI thread only (a Qt model).

#include <deque>

#include <QAbstractTableModel>
#include <QString>
#include <QVector>

#include <deltalab/core/register_map.h>
#include <deltalab/link/link_types.h>

namespace deltalab::app {

class TrafficLogModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Time, Function, Address, Count, Values, Result, RoundTrip, ColumnCount };
    /// Extra data roles, for the filter and the tests.
    enum Role {
        FunctionCodeRole = Qt::UserRole + 1, ///< int
        ErrorRole,                           ///< bool: not ok (exception, timeout…)
        AddressRole,                         ///< int: first address
        CountRole,                           ///< int
        RawRole,                             ///< QString: the raw words / bits, hex
    };

    static constexpr int kDefaultCapacity = 10000;
    /// A full buffer drops capacity() / kTrimDivisor rows at a time (500 of the default).
    static constexpr int kTrimDivisor = 20;

    explicit TrafficLogModel(QObject* parent = nullptr);

    /// Most rows kept (≥ 1); shrinking drops the oldest at once.
    void setCapacity(int rows);
    int capacity() const { return m_capacity; }
    /// Fewest rows an overflowing append drops: capacity() / kTrimDivisor.
    int trimBatch() const;

    /// Appends `entries` (sent with `order`), dropping the oldest rows beyond capacity.
    void append(const QVector<link::TrafficEntry>& entries, core::regs::WordOrder order);
    void clear();
    /// The entry behind `row`.
    const link::TrafficEntry& entry(int row) const;
    /// Entries dropped because the buffer was full, since the last clear().
    quint64 droppedCount() const { return m_dropped; }
    /// Counts `entries` dropped before they reached the model (a full queue of the window's).
    void countDropped(quint64 entries) { m_dropped += entries; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    // ---- the formatting, also for the CSV ----
    /// "Read holding registers" for 3, … ; "function N" for codes outside the map's set.
    static QString functionName(int functionCode);
    /// `entry.values` decoded as described above, space-separated ("12.500 -7.250 30.000 …").
    static QString decodeValues(const link::TrafficEntry& entry, core::regs::WordOrder order);
    /// "ok", or the exception ("exception 03: illegal data value") or error.
    static QString resultText(const link::TrafficEntry& entry);
    /// The raw words as 4-digit hex, bits as 0/1, space-separated.
    static QString rawText(const link::TrafficEntry& entry);

private:
    struct Row {
        link::TrafficEntry entry;
        QString time;     ///< [s] since the link started
        QString function; ///< "16 Write multiple registers"
        QString values;   ///< decoded
        QString result;
        QString roundTrip; ///< [ms]
    };

    Row makeRow(const link::TrafficEntry& entry, core::regs::WordOrder order) const;
    void dropOldest(int count);

    std::deque<Row> m_rows;
    int m_capacity = kDefaultCapacity;
    quint64 m_dropped = 0;
};

} // namespace deltalab::app
