/// The Traffic log on the offscreen platform against the embedded virtual robot: a target sent
/// by the session shows up as an FC16 at address 0 with the floats it carried, a write the
/// robot refuses shows up with its exception and the filters find it, Pause holds the table,
/// the CSV has the rows shown; and the model on its own: floats decoded in the word order
/// where the map has floats, raw words and bits elsewhere, a bounded buffer; the hidden log's
/// queue (TrafficEntryRing), whose memory is taken once, at construction.

#include <malloc.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include <deltalab/app/robot_session.h>
#include <deltalab/app/traffic_entry_ring.h>
#include <deltalab/app/traffic_log_filter.h>
#include <deltalab/app/traffic_log_model.h>
#include <deltalab/app/traffic_log_window.h>

#include "app_test_support.h"
#include "qt_gtest.h"

namespace deltalab::app {
namespace {

namespace regs = core::regs;
using link::TrafficEntry;

QVector<quint16> floatWords(std::initializer_list<float> values, regs::WordOrder order) {
    QVector<quint16> words;
    for (float v : values) {
        const auto w = regs::encodeFloat(v, order);
        words << w[0] << w[1];
    }
    return words;
}

/// The first row shown whose function code and address match, or -1.
int findRow(const QAbstractItemModel& m, int functionCode, int address) {
    for (int r = 0; r < m.rowCount(); ++r) {
        const QModelIndex i = m.index(r, 0);
        if (m.data(i, TrafficLogModel::FunctionCodeRole).toInt() == functionCode &&
            m.data(i, TrafficLogModel::AddressRole).toInt() == address) {
            return r;
        }
    }
    return -1;
}

QString cell(const QAbstractItemModel& m, int row, int column) {
    return m.data(m.index(row, column)).toString();
}

class TrafficLogWindowTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(test::connectFastEmbedded(session)); }

    template <typename T>
    static T* child(QWidget& w, const char* name) {
        T* found = w.findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(found, nullptr) << name;
        return found;
    }

    RobotSession session;
};

TEST_F(TrafficLogWindowTest, TargetWriteShowsAsFc16AtZeroWithItsFloats) {
    TrafficLogWindow w(session);
    EXPECT_EQ(w.objectName(), QStringLiteral("TrafficLogWindow"));
    EXPECT_EQ(w.windowTitle(), QStringLiteral("Traffic log"));
    w.show();
    ASSERT_TRUE(session.sendJointTarget({12.5, -7.25, 30.0}, {20.0, 0.0, 0.0}).ok());

    const QAbstractItemModel& shown = w.filter();
    ASSERT_EVENTUALLY(findRow(shown, 16, 0) >= 0, 5000);
    const int row = findRow(shown, 16, 0);
    EXPECT_EQ(cell(shown, row, TrafficLogModel::Function),
              QStringLiteral("16 Write multiple registers"));
    EXPECT_EQ(cell(shown, row, TrafficLogModel::Count), QStringLiteral("14"));
    // θ1..θ3, v1..v3 as floats, then the sequence number and the override as words.
    const QString values = cell(shown, row, TrafficLogModel::Values);
    EXPECT_TRUE(values.startsWith(QStringLiteral("12.500 -7.250 30.000 20.000 0.000 0.000 ")))
        << values.toStdString();
    EXPECT_TRUE(values.endsWith(QStringLiteral(" 100"))) << values.toStdString();
    EXPECT_EQ(cell(shown, row, TrafficLogModel::Result), QStringLiteral("ok"));
    EXPECT_GT(shown.data(shown.index(row, TrafficLogModel::RoundTrip)).toString().toDouble(), 0.0);
    // The feedback polls are there too: input registers with the actual angles as floats.
    const int poll = findRow(shown, 4, 0);
    ASSERT_GE(poll, 0);
    EXPECT_EQ(cell(shown, poll, TrafficLogModel::Count), QStringLiteral("22"));
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("entries shown")))
        << w.statusText().toStdString();
}

TEST_F(TrafficLogWindowTest, FiltersFindTheRefusedWriteAndCsvHasTheRowsShown) {
    TrafficLogWindow w(session);
    w.show();
    // A negative platform mass, written straight through the link: the robot refuses it.
    QSignalSpy written(&session.link(), &link::RobotLink::holdingRegistersWritten);
    session.link().writeHoldingRegisters(regs::kParMassPlatform,
                                         floatWords({-1.0f}, session.link().settings().wordOrder));
    ASSERT_EVENTUALLY(written.count() == 1, 5000);
    ASSERT_FALSE(written.at(0).at(1).toBool());
    ASSERT_TRUE(session.sendJointTarget({12.5, 0.0, 0.0}, {0.0, 0.0, 0.0}).ok());
    ASSERT_EVENTUALLY(findRow(w.filter(), 16, 0) >= 0, 5000);
    const int all = w.filter().rowCount();

    // Errors only: just the refused write, with its exception and the value it tried.
    child<QCheckBox>(w, "errorsOnlyCheck")->click();
    ASSERT_TRUE(w.filter().errorsOnly());
    ASSERT_EQ(w.filter().rowCount(), 1);
    EXPECT_EQ(findRow(w.filter(), 16, regs::kParMassPlatform), 0);
    EXPECT_EQ(cell(w.filter(), 0, TrafficLogModel::Result),
              QStringLiteral("exception 03: illegal data value"));
    EXPECT_EQ(cell(w.filter(), 0, TrafficLogModel::Values), QStringLiteral("-1.000"));
    child<QCheckBox>(w, "errorsOnlyCheck")->setChecked(false);
    EXPECT_EQ(w.filter().rowCount(), all);

    // One function code: only the FC16 rows (the target and the refused mass).
    auto* function = child<QComboBox>(w, "functionCombo");
    function->setCurrentIndex(function->findData(16));
    ASSERT_GE(w.filter().rowCount(), 2);
    for (int r = 0; r < w.filter().rowCount(); ++r) {
        EXPECT_EQ(w.filter().data(w.filter().index(r, 0), TrafficLogModel::FunctionCodeRole), 16);
    }
    function->setCurrentIndex(0);

    // An address keeps the requests that touch it; text is searched in the cells.
    auto* text = child<QLineEdit>(w, "textFilterEdit");
    // (The work cell's FC04 read of input 100-183 touches those addresses too.)
    QTest::keyClicks(text, QStringLiteral("139-141"));
    ASSERT_GE(w.filter().rowCount(), 1);
    EXPECT_GE(findRow(w.filter(), 16, regs::kParMassPlatform), 0);
    for (int r = 0; r < w.filter().rowCount(); ++r) {
        const QModelIndex index = w.filter().index(r, 0);
        const int first = w.filter().data(index, TrafficLogModel::AddressRole).toInt();
        const int count = w.filter().data(index, TrafficLogModel::CountRole).toInt();
        EXPECT_TRUE(first <= 141 && first + count - 1 >= 139) << first << "+" << count;
    }
    text->clear();
    QTest::keyClicks(text, QStringLiteral("12.500"));
    ASSERT_GE(w.filter().rowCount(), 1);
    EXPECT_GE(findRow(w.filter(), 16, 0), 0);

    // CSV: a header and the rows shown, through the injected file chooser.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("traffic.csv"));
    w.setSaveFileChooser(
        [&](QWidget*, const QString&, const QString&, const QString&) { return path; });
    const int rows = w.filter().rowCount();
    QTest::mouseClick(child<QPushButton>(w, "saveButton"), Qt::LeftButton);
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines =
        QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), rows + 1);
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("time_s,function,name,address,count,values")));
    bool target = false;
    for (const QString& line : lines) {
        target = target ||
                 (line.contains(QStringLiteral(",16,Write multiple registers,0,14,12.500 0.000 "
                                               "0.000 0.000 0.000 0.000 ")) &&
                  line.contains(QStringLiteral(",1,0,,")));
    }
    EXPECT_TRUE(target) << lines.join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("Saved"))) << w.statusText().toStdString();
    // No temporary file is left next to it.
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("traffic.csv")});
}

TEST_F(TrafficLogWindowTest, PauseHoldsTheTableAndResumeCatchesUp) {
    TrafficLogWindow w(session);
    w.show();
    ASSERT_EVENTUALLY(w.model().rowCount() > 0, 5000);
    QTest::mouseClick(child<QPushButton>(w, "pauseButton"), Qt::LeftButton);
    ASSERT_TRUE(w.isPaused());
    const int frozen = w.model().rowCount();
    ASSERT_TRUE(session.sendJointTarget({5.0, 5.0, 5.0}, {0.0, 0.0, 0.0}).ok());
    // The polls and the target's write go on and wait; the table does not move. (The write
    // may follow a few polls later: wait for it, not for a number of entries.)
    const auto writeWaiting = [&w] {
        for (int i = 0; i < w.pending().size(); ++i) {
            const TrafficEntry e = w.pending().at(i);
            if (e.functionCode == 16 && e.address == 0) {
                return true;
            }
        }
        return false;
    };
    ASSERT_EVENTUALLY(w.pendingCount() >= 10 && writeWaiting(), 5000);
    EXPECT_EQ(w.model().rowCount(), frozen);
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("paused"))) << w.statusText().toStdString();
    QTest::mouseClick(child<QPushButton>(w, "pauseButton"), Qt::LeftButton);
    EXPECT_FALSE(w.isPaused());
    EXPECT_GE(w.model().rowCount(), frozen + 10);
    EXPECT_GE(findRow(w.model(), 16, 0), 0);

    QTest::mouseClick(child<QPushButton>(w, "clearButton"), Qt::LeftButton);
    EXPECT_EQ(w.model().rowCount(), 0);
}

TEST_F(TrafficLogWindowTest, AHiddenLogDoesNoTableWorkAndShowsTheNewestEntriesWhenOpened) {
    // The default layout keeps the Traffic log hidden for a whole lab session: the link's
    // entries must not cost it a table insert, a trim or a view update each, only a bounded
    // queue of the newest ones, which appear at once when the window is opened.
    TrafficLogWindow w(session); // never shown yet
    w.model().setCapacity(20);
    QSignalSpy arrived(&session.link(), &link::RobotLink::trafficLogged);
    QSignalSpy inserted(&w.model(), &QAbstractItemModel::rowsInserted);
    QSignalSpy removed(&w.model(), &QAbstractItemModel::rowsRemoved);
    // Five times the capacity; bounded by count, with room for a slow sanitizer build.
    ASSERT_EVENTUALLY(arrived.size() >= 100, 60000);
    EXPECT_EQ(inserted.size(), 0);
    EXPECT_EQ(removed.size(), 0);
    EXPECT_EQ(w.model().rowCount(), 0);
    EXPECT_LE(w.pendingCount(), w.pendingLimit());
    EXPECT_GE(w.pendingCount(), w.model().capacity());

    w.show();
    ASSERT_EQ(w.model().rowCount(), w.model().capacity());
    EXPECT_EQ(inserted.size(), 1); // one batch
    EXPECT_EQ(w.pendingCount(), 0);
    // The newest entry the link reported is the last row.
    const auto last = arrived.last().at(0).value<link::TrafficEntry>();
    EXPECT_EQ(w.model().entry(w.model().rowCount() - 1).timestampMs, last.timestampMs);
    // Shown, it follows the traffic again.
    const int before = static_cast<int>(inserted.size());
    ASSERT_EVENTUALLY(inserted.size() > before, 5000);
    // Hidden again, it stops.
    w.hide();
    const qsizetype atHide = inserted.size();
    const qsizetype arrivedAtHide = arrived.size();
    ASSERT_EVENTUALLY(arrived.size() >= arrivedAtHide + 30, 10000);
    EXPECT_EQ(inserted.size(), atHide);
}

/// A poll's coil read as the link reports it: 32 values, its own heap block.
TrafficEntry coilPoll(qint64 timestampMs) {
    TrafficEntry e;
    e.timestampMs = timestampMs;
    e.functionCode = 1;
    e.count = 32;
    e.values = QVector<quint16>(32, 1);
    e.ok = true;
    e.roundTripMs = 0.25;
    return e;
}

/// Heap in use, every malloc arena and the mmapped blocks [bytes] (glibc; 0 under a sanitizer
/// that replaces malloc).
std::size_t heapInUse() {
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

TEST(TrafficLogWindowMemory, AHiddenLogTakesNoMoreHeapAsRequestsArrive) {
    // A hidden Traffic log sits through a whole lab session (≈ 56 requests/s): its queue must
    // take its memory when the window is built, not grow with every request until it is full —
    // which at the 20 Hz poll took minutes and was most of the pendant's creep after the first
    // one. Heap in use, compared within this run; counted in requests, not time.
    RobotSession session; // not connected: only the entries this test reports
    TrafficLogWindow w(session);
    const int capacity = w.model().capacity();
    qint64 t = 0;
    for (int i = 0; i < 100; ++i) { // first-use allocations of the signal path
        emit session.link().trafficLogged(coilPoll(t++));
    }
    const std::size_t before = heapInUse();
    for (int i = 0; i < 3 * capacity; ++i) {
        emit session.link().trafficLogged(coilPoll(t++));
    }
    const std::size_t after = heapInUse();
    // Before the fix: ≈ 3 MiB (a QVector of up to 11 251 entries, each with its values' block).
    EXPECT_LT(after, before + 256 * 1024) << "grew " << (after - before) / 1024 << " KiB";
    EXPECT_EQ(w.pendingCount(), capacity);
    EXPECT_EQ(w.model().rowCount(), 0);

    // Opened, it shows the newest `capacity` requests, whole, and counts the rest as dropped.
    w.show();
    ASSERT_EQ(w.model().rowCount(), capacity);
    EXPECT_EQ(w.model().entry(0).timestampMs, t - capacity);
    EXPECT_EQ(w.model().entry(capacity - 1).timestampMs, t - 1);
    EXPECT_EQ(w.model().entry(capacity - 1).values, QVector<quint16>(32, 1));
    EXPECT_EQ(w.model().droppedCount(), static_cast<quint64>(100 + 3 * capacity - capacity));
}

TEST(TrafficLogWindowMemory, AnOpenLogTakesNoMoreHeapAsItsTableFillsAndTrims) {
    // An open Traffic log fills its table for minutes (10 000 rows at ≈ 56 requests/s) and then
    // trims it: its rows must take their memory when the window is built, not one block of
    // formatted text per request. Heap in use, compared within this run; counted in
    // requests, not time.
    RobotSession session; // not connected: only the entries this test reports
    TrafficLogWindow w(session);
    w.show();
    const int capacity = w.model().capacity();
    qint64 t = 0;
    const auto feed = [&](int entries) {
        for (int i = 0; i < entries; ++i) {
            emit session.link().trafficLogged(coilPoll(t++));
            if (t % 6 == 0) { // a flush every two polls' worth, as at the 20 Hz poll
                w.flush();
            }
        }
        w.flush();
        QCoreApplication::processEvents(); // the view lays out and paints the newest rows
    };
    feed(300); // first-use allocations of the signal path, the view and the proxy
    const std::size_t start = heapInUse();
    feed(capacity - 300);
    ASSERT_EQ(w.model().rowCount(), capacity);
    const std::size_t full = heapInUse();
    feed(2 * capacity);
    const std::size_t after = heapInUse();
    // Before the fix: ≈ 6 MiB while the table filled (a row of five formatted strings and
    // the entry's values, ≈ 560 bytes, per request). What is left is the proxy's and the
    // header's row index (a few bytes per row).
    EXPECT_LT(full, start + 512 * 1024) << "filling grew " << (full - start) / 1024 << " KiB";
    EXPECT_LT(after, full + 256 * 1024) << "trimming grew " << (after - full) / 1024 << " KiB";

    // It shows the newest rows, whole, and counts the rest as dropped.
    const TrafficLogModel& m = w.model();
    ASSERT_GE(m.rowCount(), capacity - m.trimBatch());
    ASSERT_LE(m.rowCount(), capacity);
    EXPECT_EQ(m.entry(m.rowCount() - 1).timestampMs, t - 1);
    EXPECT_EQ(m.entry(0).timestampMs, t - m.rowCount());
    EXPECT_EQ(m.droppedCount(), static_cast<quint64>(t - m.rowCount()));
    EXPECT_EQ(w.filter().rowCount(), m.rowCount());
    const int last = m.rowCount() - 1;
    EXPECT_EQ(cell(m, last, TrafficLogModel::Time),
              QString::number(static_cast<double>(t - 1) / 1000.0, 'f', 3));
    EXPECT_EQ(cell(m, last, TrafficLogModel::Values),
              QStringLiteral("11111111 11111111 11111111 11111111"));
    EXPECT_EQ(m.data(m.index(last, TrafficLogModel::Values), Qt::ToolTipRole).toString(),
              QStringLiteral("raw: ") +
                  QStringList(32, QStringLiteral("1")).join(QLatin1Char(' ')));
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("older ones dropped (buffer of 10000)")))
        << w.statusText().toStdString();
}

TEST(TrafficEntryRing, KeepsTheNewestEntriesWholeInTheMemoryItTookAtConstruction) {
    TrafficEntryRing ring(4);
    EXPECT_EQ(ring.capacity(), 4);
    EXPECT_TRUE(ring.isEmpty());
    // Short (inline) and long (a parameter block: on the heap) values, an error text.
    QVector<TrafficEntry> sent;
    for (int i = 0; i < 7; ++i) {
        TrafficEntry e = coilPoll(100 + i);
        e.address = i;
        if (i % 3 == 0) {
            e.functionCode = 3;
            e.address = 100;
            e.count = 102;
            e.values = QVector<quint16>(102);
            for (int k = 0; k < 102; ++k) {
                e.values[k] = static_cast<quint16>(k * 7 + i);
            }
        }
        if (i == 5) {
            e.ok = false;
            e.exceptionCode = 3;
            e.error = QStringLiteral("Modbus exception 03");
            e.values = {};
        }
        ring.push(e);
        sent.push_back(e);
    }
    EXPECT_EQ(ring.size(), 4);
    EXPECT_EQ(ring.droppedCount(), 3u);
    for (int i = 0; i < 4; ++i) {
        const TrafficEntry got = ring.at(i);
        const TrafficEntry& want = sent[3 + i];
        EXPECT_EQ(got.timestampMs, want.timestampMs) << i;
        EXPECT_EQ(got.functionCode, want.functionCode) << i;
        EXPECT_EQ(got.address, want.address) << i;
        EXPECT_EQ(got.count, want.count) << i;
        EXPECT_EQ(got.values, want.values) << i;
        EXPECT_EQ(got.ok, want.ok) << i;
        EXPECT_EQ(got.exceptionCode, want.exceptionCode) << i;
        EXPECT_EQ(got.error, want.error) << i;
        EXPECT_EQ(got.roundTripMs, want.roundTripMs) << i;
    }
    const QVector<TrafficEntry> all = ring.takeAll();
    ASSERT_EQ(all.size(), 4);
    EXPECT_EQ(all.front().timestampMs, 103);
    EXPECT_EQ(all.back().timestampMs, 106);
    EXPECT_TRUE(ring.isEmpty());
    EXPECT_EQ(ring.capacity(), 4); // the memory stays

    // A smaller capacity keeps the newest entries.
    for (int i = 0; i < 3; ++i) {
        ring.push(sent[static_cast<qsizetype>(i)]);
    }
    ring.setCapacity(2);
    ASSERT_EQ(ring.size(), 2);
    EXPECT_EQ(ring.at(0).timestampMs, 101);
    EXPECT_EQ(ring.at(1).values, sent[2].values);
    EXPECT_EQ(ring.droppedCount(), 1u);
}

// ---- the model on its own ----

/// Where the main window opens it (its size hint): every header whole, and room in Values for
/// five decoded floats rather than "53.1…".
TEST(TrafficLogWindowSize, AtItsOwnSizeNoColumnIsCutOff) {
    RobotSession session;
    TrafficLogWindow window(session);
    window.resize(window.sizeHint());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    const auto* table = window.findChild<QTableView*>(QStringLiteral("table"));
    ASSERT_NE(table, nullptr);
    const QHeaderView* header = table->horizontalHeader();
    for (int c = 0; c < TrafficLogModel::ColumnCount; ++c) {
        const QString title = table->model()->headerData(c, Qt::Horizontal).toString();
        // The title's text and the sort indicator's room.
        EXPECT_GE(header->sectionSize(c), header->fontMetrics().horizontalAdvance(title) + 8)
            << title.toStdString();
    }
    EXPECT_GE(header->sectionSize(TrafficLogModel::Values), TrafficLogWindow::kValuesWidthPx - 4);
    EXPECT_LE(window.sizeHint().width(), 1280 - 16); // and it fits a laptop's screen
}

TEST(TrafficLogModel, DecodesFloatsInTheWordOrderWhereTheMapHasFloats) {
    const auto order = regs::WordOrder::CDAB;
    TrafficEntry inputs;
    inputs.functionCode = 4;
    inputs.address = 0;
    inputs.count = 22;
    inputs.ok = true;
    inputs.values =
        floatWords({1.5f, -2.25f, 3.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -200.125f}, order);
    inputs.values << 0x0003 << 0 << 7 << 1; // status, reason, sequence, map version
    EXPECT_EQ(TrafficLogModel::decodeValues(inputs, order),
              QStringLiteral("1.500 -2.250 3.000 0.000 0.000 0.000 0.000 0.000 -200.125 3 0 7 1"));

    // Parameters: Kp of joint 1 onwards are floats; drive enable and gravity are words.
    TrafficEntry params;
    params.functionCode = 3;
    params.address = regs::kParAcceleration + 4;
    params.count = 4;
    params.ok = true;
    params.values = floatWords({400.0f}, order);
    params.values << 7 << 1;
    EXPECT_EQ(TrafficLogModel::decodeValues(params, order), QStringLiteral("400.000 7 1"));
    // The same words in ABCD read as another float: the order matters.
    EXPECT_NE(TrafficLogModel::decodeValues(params, regs::WordOrder::ABCD),
              QStringLiteral("400.000 7 1"));

    // Starting in the middle of a float: that word is raw.
    TrafficEntry half;
    half.functionCode = 3;
    half.address = 1;
    half.count = 3;
    half.ok = true;
    half.values = {0x1234, 0x4148, 0x0000}; // …, then 12.5 in ABCD
    EXPECT_EQ(TrafficLogModel::decodeValues(half, regs::WordOrder::ABCD),
              QStringLiteral("4660 12.500"));
    EXPECT_EQ(TrafficLogModel::rawText(half), QStringLiteral("1234 4148 0000"));

    // Coils: bits, eight to a group.
    TrafficEntry coils;
    coils.functionCode = 1;
    coils.count = 10;
    coils.ok = true;
    coils.values = {1, 0, 1, 0, 0, 0, 0, 0, 1, 1};
    EXPECT_EQ(TrafficLogModel::decodeValues(coils, order), QStringLiteral("10100000 11"));

    TrafficEntry refused;
    refused.functionCode = 16;
    refused.exceptionCode = 3;
    refused.error = QStringLiteral("illegal data value");
    EXPECT_EQ(TrafficLogModel::resultText(refused),
              QStringLiteral("exception 03: illegal data value"));
    TrafficEntry lost;
    lost.functionCode = 3;
    lost.error = QStringLiteral("no reply (watchdog)");
    EXPECT_EQ(TrafficLogModel::resultText(lost), QStringLiteral("no reply (watchdog)"));
}

TEST(TrafficLogModel, KeepsTheNewestEntriesWithinItsCapacity) {
    TrafficLogModel model;
    model.setCapacity(5);
    QVector<TrafficEntry> batch;
    for (int i = 0; i < 8; ++i) {
        TrafficEntry e;
        e.functionCode = 3;
        e.address = i;
        e.count = 1;
        e.ok = true;
        e.values = {static_cast<quint16>(i)};
        batch << e;
    }
    model.append(batch.mid(0, 3), regs::WordOrder::ABCD);
    EXPECT_EQ(model.rowCount(), 3);
    model.append(batch.mid(3), regs::WordOrder::ABCD);
    ASSERT_EQ(model.rowCount(), 5);
    EXPECT_EQ(model.entry(0).address, 3);
    EXPECT_EQ(model.entry(4).address, 7);
    EXPECT_EQ(model.droppedCount(), 3u);
    // A batch larger than the buffer keeps its newest entries.
    model.append(batch, regs::WordOrder::ABCD);
    EXPECT_EQ(model.entry(0).address, 3);
    model.clear();
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_EQ(model.droppedCount(), 0u);
}

TEST(TrafficLogModel, DecodesEachRowInTheWordOrderItWasAppendedWith) {
    // Rows are decoded only when shown, maybe after the link's order changed: each keeps its own.
    TrafficLogModel model;
    TrafficEntry target;
    target.functionCode = 16;
    target.count = 2;
    target.ok = true;
    target.values = floatWords({12.5f}, regs::WordOrder::CDAB);
    model.append({target}, regs::WordOrder::CDAB);
    target.values = floatWords({-3.0f}, regs::WordOrder::ABCD);
    model.append({target}, regs::WordOrder::ABCD);
    ASSERT_EQ(model.rowCount(), 2);
    EXPECT_EQ(cell(model, 0, TrafficLogModel::Values), QStringLiteral("12.500"));
    EXPECT_EQ(cell(model, 1, TrafficLogModel::Values), QStringLiteral("-3.000"));
    EXPECT_EQ(cell(model, 1, TrafficLogModel::Function),
              QStringLiteral("16 Write multiple registers"));
    EXPECT_EQ(cell(model, 1, TrafficLogModel::Result), QStringLiteral("ok"));
    // Shrinking keeps the newest rows, with their order.
    model.setCapacity(1);
    ASSERT_EQ(model.rowCount(), 1);
    EXPECT_EQ(cell(model, 0, TrafficLogModel::Values), QStringLiteral("-3.000"));
    EXPECT_EQ(model.droppedCount(), 1u);
}

/// A filter that counts the rows it is asked about.
class CountingFilter : public TrafficLogFilter {
public:
    mutable int asked = 0;

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override {
        ++asked;
        return TrafficLogFilter::filterAcceptsRow(sourceRow, sourceParent);
    }
};

TEST(TrafficLogFilter, LooksOnlyAtTheNewRowsOfAnAppendEvenWhenTheBufferTrims) {
    // Text filters format the cells they search: a full table must not be searched again on
    // every append or trim, only the rows that came.
    TrafficLogModel model;
    model.setCapacity(100);
    CountingFilter filter;
    filter.setSourceModel(&model);
    filter.setText(QStringLiteral("watchdog"));
    int appended = 0;
    const auto poll = [&] {
        QVector<TrafficEntry> batch(3);
        for (TrafficEntry& e : batch) {
            e.functionCode = 1;
            e.count = 8;
            e.values = QVector<quint16>(8, 1);
            e.ok = appended++ % 2 == 0;
            e.error = e.ok ? QString() : QStringLiteral("no reply (watchdog)");
        }
        model.append(batch, regs::WordOrder::ABCD);
    };
    while (appended < 2 * model.capacity()) { // full, and trimmed several times
        poll();
    }
    ASSERT_GT(filter.rowCount(), 0); // the proxy maps its rows now, and from here follows
    filter.asked = 0;
    const quint64 dropped = model.droppedCount();
    for (int i = 0; i < 20; ++i) {
        poll();
    }
    ASSERT_GT(model.droppedCount(), dropped); // it trimmed meanwhile
    EXPECT_EQ(filter.asked, 60);
    // Every other request had no reply, and only those show.
    EXPECT_NEAR(filter.rowCount(), model.rowCount() / 2.0, 0.5);
    for (int r = 0; r < filter.rowCount(); ++r) {
        ASSERT_EQ(cell(filter, r, TrafficLogModel::Result), QStringLiteral("no reply (watchdog)"))
            << r;
    }
}

TEST(TrafficLogModel, AFullBufferDropsItsOldestRowsInBatches) {
    // Polls arrive three entries at a time; each removal costs a proxy and a view a pass over
    // all their rows, so a full buffer must not remove rows on every append.
    TrafficLogModel model;
    model.setCapacity(100);
    ASSERT_EQ(model.trimBatch(), 5);
    QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
    int appended = 0;
    for (int i = 0; i < 400; ++i) {
        QVector<TrafficEntry> batch(3);
        for (TrafficEntry& e : batch) {
            e.functionCode = 4;
            e.address = appended++;
            e.ok = true;
        }
        model.append(batch, regs::WordOrder::ABCD);
        ASSERT_LE(model.rowCount(), model.capacity());
        if (appended >= model.capacity()) {
            ASSERT_GE(model.rowCount(), model.capacity() - model.trimBatch());
        }
        // The newest entry is always the last row, and the rows are in order.
        ASSERT_EQ(model.entry(model.rowCount() - 1).address, appended - 1);
        ASSERT_EQ(model.entry(0).address, appended - model.rowCount());
    }
    const auto dropped = static_cast<qsizetype>(model.droppedCount());
    EXPECT_EQ(dropped, appended - model.rowCount());
    // 1100 rows dropped: in removals of at least trimBatch() rows, not one per append (300).
    EXPECT_LE(removed.size(), dropped / model.trimBatch());
    EXPECT_GE(removed.size(), dropped / (model.trimBatch() + 2));
}

} // namespace
} // namespace deltalab::app
