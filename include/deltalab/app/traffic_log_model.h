#pragma once

/// TrafficLogModel: the Modbus requests and replies the RobotLink reported (link::TrafficEntry),
/// as a table for the Traffic log window — time, function, address, count, values decoded,
/// result, round-trip time. A bounded buffer: it never holds more than capacity() rows; when an
/// append would overflow it, the oldest rows go, at least trimBatch() of them at once (so a
/// full buffer holds between capacity() − trimBatch() and capacity() rows).
///
/// Values are decoded in the word order the entry was sent with: registers that are float
/// pairs in the register map (core::regs::startsFloat — targets, speeds, actuals, x,y,z, the
/// float parameters) as floats with 3 significant decimals, other registers as unsigned words,
/// coils and discrete inputs as bits. The raw words stay available (RawRole, the tooltip and
/// the CSV).
///
/// Flat in memory and cheap at high rates: the rows are the raw entries in a TrafficEntryRing
/// of the model's capacity, allocated at construction (so an open log takes no more memory
/// after its first minute than before it), and a cell's text is made only when data() is
/// asked for it — by the view for the rows on screen, by the filter when it searches text, by
/// the CSV. Rows are appended in batches (one beginInsertRows per batch) and a full buffer
/// drops its oldest rows in one beginRemoveRows per trimBatch(), which moves the ring's start
/// and frees nothing but the rare entry's own heap block.
///
/// Threading: GUI thread only (a Qt model).

#include <QAbstractTableModel>
#include <QString>
#include <QVector>

#include <deltalab/app/traffic_entry_ring.h>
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
    /// The entry behind `row` (a copy).
    link::TrafficEntry entry(int row) const;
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
    using EntryView = TrafficEntryRing::EntryView;

    static QString decodeValues(int functionCode, int address, const quint16* values,
                                qsizetype count, core::regs::WordOrder order);
    static QString resultText(bool ok, int exceptionCode, const QString& error);
    static QString rawText(int functionCode, const quint16* values, qsizetype count);
    QString displayText(const EntryView& entry, int column) const;
    void dropOldest(int count);

    TrafficEntryRing m_rows; ///< the rows, oldest first; its capacity is the model's
    int m_capacity = kDefaultCapacity;
    quint64 m_dropped = 0;
};

} // namespace deltalab::app
