#include <algorithm>

#include <deltalab/app/traffic_entry_ring.h>

namespace deltalab::app {

TrafficEntryRing::TrafficEntryRing(int capacity)
    // Value-initialised slots: every page is written now, so the memory is resident from the
    // start rather than paged in as the ring fills.
    : m_slots(static_cast<std::size_t>(std::max(1, capacity))) {}

void TrafficEntryRing::setCapacity(int capacity) {
    capacity = std::max(1, capacity);
    if (capacity == this->capacity()) {
        return;
    }
    const quint64 dropped = m_dropped;
    QVector<link::TrafficEntry> kept;
    QVector<core::regs::WordOrder> orders;
    kept.reserve(m_size);
    orders.reserve(m_size);
    for (int i = 0; i < m_size; ++i) {
        kept.push_back(at(i));
        orders.push_back(m_slots[slotIndex(i)].order);
    }
    clear();
    m_slots = std::vector<Slot>(static_cast<std::size_t>(capacity));
    m_first = 0;
    m_size = 0;
    for (qsizetype i = 0; i < kept.size(); ++i) {
        push(kept[i], orders[i]);
    }
    m_dropped += dropped;
}

std::size_t TrafficEntryRing::slotIndex(int index) const {
    return static_cast<std::size_t>((m_first + index) % capacity());
}

void TrafficEntryRing::push(const link::TrafficEntry& e, core::regs::WordOrder order) {
    Slot* slot = nullptr;
    if (m_size < capacity()) {
        slot = &m_slots[slotIndex(m_size)];
        ++m_size;
    } else {
        slot = &m_slots[static_cast<std::size_t>(m_first)];
        m_first = (m_first + 1) % capacity();
        ++m_dropped;
    }
    static_cast<EntryHead&>(*slot) =
        EntryHead{e.timestampMs, e.roundTripMs,   e.functionCode, e.address,
                  e.count,       e.exceptionCode, e.ok,           order};
    if (e.values.size() <= kInlineValues) {
        slot->valueCount = static_cast<int>(e.values.size());
        std::copy(e.values.cbegin(), e.values.cend(), slot->inlineValues.begin());
        slot->heapValues = {};
    } else {
        slot->valueCount = -1;
        slot->heapValues = e.values; // shared, not copied
    }
    slot->error = e.error; // empty (no heap) unless the request failed
}

link::TrafficEntry TrafficEntryRing::at(int index) const {
    const Slot& s = m_slots[slotIndex(index)];
    link::TrafficEntry e;
    e.timestampMs = s.timestampMs;
    e.roundTripMs = s.roundTripMs;
    e.functionCode = s.functionCode;
    e.address = s.address;
    e.count = s.count;
    e.exceptionCode = s.exceptionCode;
    e.ok = s.ok;
    if (s.valueCount >= 0) {
        e.values =
            QVector<quint16>(s.inlineValues.cbegin(), s.inlineValues.cbegin() + s.valueCount);
    } else {
        e.values = s.heapValues;
    }
    e.error = s.error;
    return e;
}

TrafficEntryRing::EntryView TrafficEntryRing::view(int index) const {
    const Slot& s = m_slots[slotIndex(index)];
    EntryView v;
    static_cast<EntryHead&>(v) = s;
    if (s.valueCount >= 0) {
        v.values = s.inlineValues.data();
        v.valueCount = s.valueCount;
    } else {
        v.values = s.heapValues.constData();
        v.valueCount = s.heapValues.size();
    }
    v.error = &s.error;
    return v;
}

void TrafficEntryRing::release(Slot& s) {
    s.heapValues = {};
    s.error = {};
}

void TrafficEntryRing::removeOldest(int count) {
    count = std::clamp(count, 0, m_size);
    for (int i = 0; i < count; ++i) {
        release(m_slots[slotIndex(i)]);
    }
    m_first = (m_first + count) % capacity();
    m_size -= count;
}

QVector<link::TrafficEntry> TrafficEntryRing::takeAll() {
    QVector<link::TrafficEntry> all;
    all.reserve(m_size);
    for (int i = 0; i < m_size; ++i) {
        all.push_back(at(i));
    }
    clear();
    return all;
}

void TrafficEntryRing::clear() {
    // Only the slots that own heap memory need emptying; the rest is overwritten by push().
    for (int i = 0; i < m_size; ++i) {
        release(m_slots[slotIndex(i)]);
    }
    m_first = 0;
    m_size = 0;
    m_dropped = 0;
}

} // namespace deltalab::app
