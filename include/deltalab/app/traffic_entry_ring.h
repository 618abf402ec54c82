#pragma once

/// TrafficEntryRing: a first-in first-out store of link::TrafficEntry with a fixed capacity
/// whose memory is allocated — and written, so that it is resident — when the capacity is set,
/// not as entries arrive. The Traffic log keeps the link's requests in two of them for a whole
/// lab session: the queue of a hidden (or paused) window, and the rows of its table
/// (TrafficLogModel). The pendant's memory reaches its size at start instead of growing for
/// the minutes a ring takes to fill (≈ 3 at the 20 Hz poll), and a full ring costs no
/// allocation per request.
///
/// Each slot holds the entry's plain fields and up to kInlineValues values in place (every
/// request of the poll cycle and every target write fits); a longer request (a parameter
/// block) or an error text is kept as the entry's own implicitly shared QVector / QString, so
/// only those rare entries own heap memory. Pushing into a full ring overwrites the oldest
/// entry.
///
/// Each entry also keeps the word order it is to be decoded with (the table's rows are decoded
/// only when shown, maybe after the link's order changed).
///
/// Threading: a plain value; used from one thread (the GUI thread's Traffic log).

#include <array>
#include <cstddef>
#include <vector>

#include <QString>
#include <QVector>

#include <deltalab/core/register_map.h>
#include <deltalab/link/link_types.h>

namespace deltalab::app {

class TrafficEntryRing {
public:
    /// Values a slot holds without a heap allocation: a coil poll (32), the input registers
    /// (22), a target write (14).
    static constexpr int kInlineValues = 32;

    /// Room for `capacity` entries (≥ 1), allocated and touched now.
    explicit TrafficEntryRing(int capacity);

    int capacity() const { return static_cast<int>(m_slots.size()); }
    int size() const { return m_size; }
    bool isEmpty() const { return m_size == 0; }
    /// Entries overwritten because the ring was full, since the last takeAll() or clear().
    quint64 droppedCount() const { return m_dropped; }

    /// An entry's plain fields (link::TrafficEntry's without the values and the error), and the
    /// word order it is to be decoded with.
    struct EntryHead {
        qint64 timestampMs = 0;
        double roundTripMs = 0;
        int functionCode = 0;
        int address = 0;
        int count = 0;
        int exceptionCode = 0;
        bool ok = false;
        core::regs::WordOrder order = core::regs::WordOrder::ABCD;
    };

    /// An entry where it is stored, without a copy: valid until the ring next changes.
    struct EntryView : EntryHead {
        const quint16* values = nullptr; ///< `valueCount` of them
        qsizetype valueCount = 0;
        const QString* error = nullptr; ///< never null
    };

    /// Re-allocates for `capacity` entries (≥ 1), keeping the newest ones that fit.
    void setCapacity(int capacity);
    /// Appends `entry`, to be decoded in `order`; when full, the oldest entry goes.
    void push(const link::TrafficEntry& entry,
              core::regs::WordOrder order = core::regs::WordOrder::ABCD);
    /// The entry `index` places after the oldest (0 = the oldest).
    link::TrafficEntry at(int index) const;
    /// The same entry in place, and the word order it was pushed with.
    EntryView view(int index) const;
    /// Removes the `count` oldest entries (not counted as dropped); no memory is freed but
    /// theirs on the heap.
    void removeOldest(int count);
    /// Every entry, oldest first; the ring is then empty (its memory stays).
    QVector<link::TrafficEntry> takeAll();
    void clear();

private:
    struct Slot : EntryHead {
        int valueCount = 0; ///< values in `inlineValues`; −1: they are in `heapValues`
        std::array<quint16, kInlineValues> inlineValues{};
        QVector<quint16> heapValues; ///< only for more than kInlineValues values
        QString error;
    };

    std::size_t slotIndex(int index) const;
    static void release(Slot& slot);

    std::vector<Slot> m_slots;
    int m_first = 0; ///< slot of the oldest entry
    int m_size = 0;
    quint64 m_dropped = 0;
};

} // namespace deltalab::app
