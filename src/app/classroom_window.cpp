#include <algorithm>

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QGridLayout>
#include <QProcess>

#include <deltalab/app/classroom_window.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/register_table.h>

#include "form.h"
#include "ui_classroom_window.h"

namespace deltalab::app {

namespace regs = core::regs;

namespace {

/// A fault Inject can set: one register of the Faults page and its value.
struct FaultChoice {
    QString label;
    std::uint16_t address = 0;
    std::uint16_t value = 0;
};

/// The faults of the register table an instructor sets with one whole number: every choice of
/// the rows that have choices (a stalled joint, a stuck sensor), and an exercise value for the
/// transport faults (a slow wire, a wire that fails now and then).
std::vector<FaultChoice> faultChoices() {
    std::vector<FaultChoice> out;
    for (const regs::RegisterInfo* row : regs::rowsOf(regs::Page::Faults)) {
        if (!row->writable(regs::Writer::Instructor) || row->type != regs::Type::UInt16) {
            continue;
        }
        if (row->choices) {
            for (int v = 1; !row->choice(v).empty(); ++v) {
                out.push_back({QStringLiteral("%1: %2").arg(QString::fromUtf8(row->name),
                                                            QString::fromStdString(row->choice(v))),
                               row->address, static_cast<std::uint16_t>(v)});
            }
        }
    }
    const std::pair<std::uint16_t, std::uint16_t> exercises[] = {
        {regs::kParFaultDelayMs, 300}, {regs::kParFaultExceptionPermille, 100}};
    for (const auto& [address, value] : exercises) {
        const regs::RegisterInfo* row = regs::find(regs::Table::HoldingRegisters, address);
        out.push_back({QStringLiteral("%1: %2 %3")
                           .arg(QString::fromUtf8(row->name))
                           .arg(value)
                           .arg(QString::fromUtf8(row->unit)),
                       address, value});
    }
    return out;
}

/// Every fault back to its default, as one write: the instructor rows of the Faults page are
/// consecutive registers (their floats are 0, the same words in every order).
std::pair<int, QVector<quint16>> clearedFaults() {
    std::vector<const regs::RegisterInfo*> rows;
    for (const regs::RegisterInfo* row : regs::rowsOf(regs::Page::Faults)) {
        if (row->writable(regs::Writer::Instructor)) {
            rows.push_back(row);
        }
    }
    const std::uint16_t first = rows.front()->address;
    QVector<quint16> values(static_cast<qsizetype>(rows.back()->end() - first), 0);
    for (const regs::RegisterInfo* row : rows) {
        if (row->type != regs::Type::Float) {
            values[row->address - first] = static_cast<quint16>(row->defaultOf());
        }
    }
    return {first, values};
}

/// How the Faulted first sort ranks a robot: the ones that need the instructor first.
int urgency(const TileState& s) {
    if (s.faulted()) {
        return 0;
    }
    if (s.link != link::WatchState::Connected) {
        return 1;
    }
    return s.held() ? 2 : 3;
}

bool startWatchPendant(const RosterEntry& robot) {
    return QProcess::startDetached(QCoreApplication::applicationFilePath(),
                                   {QStringLiteral("--host"), robot.host, QStringLiteral("--port"),
                                    QString::number(robot.observerPort)});
}

} // namespace

ClassroomWindow::ClassroomWindow(QWidget* parent)
    : QWidget(parent)
    , m_ui(setUpForm<::Ui::ClassroomWindow>(this))
    , m_launcher(&startWatchPendant) {
    new QGridLayout(m_ui->tilesWidget);
    m_ui->tilesArea->viewport()->installEventFilter(this);
    for (const FaultChoice& f : faultChoices()) {
        m_ui->faultCombo->addItem(f.label, QVariantList{f.address, f.value});
    }
    m_clock.start();
    m_refresh.setInterval(kRefreshMs);
    connect(&m_refresh, &QTimer::timeout, this, &ClassroomWindow::refresh);
    connect(&m_watch, &link::LabWatch::readingReceived, this, &ClassroomWindow::onReading);
    connect(&m_watch, &link::LabWatch::stateChanged, this, &ClassroomWindow::onState);
    connect(&m_watch, &link::LabWatch::instructorWriteDone, this, &ClassroomWindow::onWriteDone);
    connect(m_ui->openRosterButton, &QPushButton::clicked, this, &ClassroomWindow::openRoster);
    connect(m_ui->sortCombo, &QComboBox::currentIndexChanged, this, [this] { relayout(); });
    connect(m_ui->idleFilter, &QCheckBox::toggled, this, [this] { relayout(); });
    connect(m_ui->idleMinutes, &QSpinBox::valueChanged, this, [this] { relayout(); });
    connect(m_ui->selectAllButton, &QPushButton::clicked, this, [this] {
        const bool all = std::all_of(m_shown.begin(), m_shown.end(), [this](int i) {
            return m_tiles[std::size_t(i)]->isSelected();
        });
        for (int i : m_shown) {
            m_tiles[static_cast<std::size_t>(i)]->setSelected(!all);
        }
    });
    connect(m_ui->injectButton, &QPushButton::clicked, this, &ClassroomWindow::inject);
    connect(m_ui->clearButton, &QPushButton::clicked, this, &ClassroomWindow::clearFaults);
    connect(m_ui->holdAllButton, &QPushButton::clicked, this, &ClassroomWindow::holdAll);
    updateActions();
}

ClassroomWindow::ClassroomWindow(RobotSession&, QWidget* parent)
    : ClassroomWindow(parent) {}

ClassroomWindow::~ClassroomWindow() = default;

bool ClassroomWindow::loadRoster(const QString& path) {
    const RosterResult roster = app::loadRoster(path);
    if (!roster.ok()) {
        showStatus(m_ui->statusLabel, roster.error, Tone::Error);
        return false;
    }
    setRoster(roster.robots, QDir::toNativeSeparators(path));
    return true;
}

void ClassroomWindow::openRoster() {
    openFile(
        this, [] { return true; }, m_chooseFile, tr("Open a roster"), QString(),
        tr("Rosters (*.csv *.txt);;All files (*)"),
        [this](const QString& path) { loadRoster(path); });
}

void ClassroomWindow::setRoster(const std::vector<RosterEntry>& robots, const QString& title) {
    for (ClassroomTile* tile : m_tiles) {
        delete tile;
    }
    m_tiles.clear();
    m_shown.clear();
    m_roster = robots;
    m_states.assign(robots.size(), TileState{});
    const qint64 now = m_clock.elapsed();
    std::vector<link::WatchedRobot> watched;
    for (std::size_t i = 0; i < robots.size(); ++i) {
        m_states[i].lastMotionMs = now;
        auto* tile = new ClassroomTile(robots[i].name, m_ui->tilesWidget);
        tile->setObjectName(QStringLiteral("tile%1").arg(i + 1));
        tile->setToolTip(tr("%1 — %2, observer port %3, instructor port %4. Click to watch it "
                            "in a read-only pendant")
                             .arg(robots[i].name, robots[i].host)
                             .arg(robots[i].observerPort)
                             .arg(robots[i].instructorPort != 0
                                      ? QString::number(robots[i].instructorPort)
                                      : tr("none")));
        connect(tile, &ClassroomTile::opened, this, [this, i] {
            const RosterEntry& robot = m_roster[i];
            if (m_launcher(robot)) {
                showStatus(m_ui->statusLabel, tr("Watching %1 in a read-only pendant (%2:%3)")
                                                  .arg(robot.name, robot.host)
                                                  .arg(robot.observerPort));
            } else {
                showStatus(m_ui->statusLabel,
                           tr("Cannot start a pendant to watch %1").arg(robot.name), Tone::Error);
            }
        });
        connect(tile, &ClassroomTile::selectionChanged, this, &ClassroomWindow::updateActions);
        m_tiles.push_back(tile);
        watched.push_back({robots[i].host, robots[i].observerPort, robots[i].instructorPort});
    }
    m_watch.watch(watched);
    m_ui->rosterLabel->setText(
        tr("%1: %2 robots, each polled every %3 ms")
            .arg(title)
            .arg(robots.size())
            .arg(link::LabWatch::pollIntervalFor(static_cast<int>(robots.size()))));
    showStatus(m_ui->statusLabel, {});
    relayout(true);
    refresh();
    m_refresh.start();
    updateActions();
}

ClassroomTile* ClassroomWindow::tile(int robot) const {
    return robot >= 0 && static_cast<std::size_t>(robot) < m_tiles.size()
               ? m_tiles[static_cast<std::size_t>(robot)]
               : nullptr;
}

QString ClassroomWindow::statusText() const {
    return m_ui->statusLabel->text();
}

void ClassroomWindow::onReading(int robot, const link::WatchReading& reading) {
    if (robot < 0 || static_cast<std::size_t>(robot) >= m_states.size()) {
        return;
    }
    TileState& s = m_states[static_cast<std::size_t>(robot)];
    const int before = urgency(s);
    s.take(reading, m_clock.elapsed());
    m_tiles[static_cast<std::size_t>(robot)]->showState(s, m_clock.elapsed());
    if (urgency(s) != before) {
        relayout();
    }
}

void ClassroomWindow::onState(int robot, link::WatchState state, const QString& reason) {
    if (robot < 0 || static_cast<std::size_t>(robot) >= m_states.size()) {
        return;
    }
    TileState& s = m_states[static_cast<std::size_t>(robot)];
    const int before = urgency(s);
    s.link = state;
    s.reason = reason;
    m_tiles[static_cast<std::size_t>(robot)]->showState(s, m_clock.elapsed());
    if (urgency(s) != before) {
        relayout();
    }
}

void ClassroomWindow::refresh() {
    const qint64 now = m_clock.elapsed();
    for (std::size_t i = 0; i < m_tiles.size(); ++i) {
        m_tiles[i]->showState(m_states[i], now);
    }
    relayout();
}

void ClassroomWindow::relayout(bool force) {
    std::vector<int> order(m_roster.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = static_cast<int>(i);
    }
    if (m_ui->idleFilter->isChecked()) {
        const qint64 limitMs = qint64{m_ui->idleMinutes->value()} * 60 * 1000;
        const qint64 now = m_clock.elapsed();
        order.erase(std::remove_if(order.begin(), order.end(),
                                   [&](int i) {
                                       return now - m_states[std::size_t(i)].lastMotionMs <=
                                              limitMs;
                                   }),
                    order.end());
    }
    if (m_ui->sortCombo->currentIndex() == 1) {
        std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
            return urgency(m_states[std::size_t(a)]) < urgency(m_states[std::size_t(b)]);
        });
    }
    const int tileWidth = m_tiles.empty() ? 1 : m_tiles.front()->sizeHint().width();
    auto* grid = static_cast<QGridLayout*>(m_ui->tilesWidget->layout());
    const int spacing = std::max(0, grid->horizontalSpacing());
    const int columns = std::max(
        1, (m_ui->tilesArea->viewport()->width() - 2 * grid->contentsMargins().left() + spacing) /
               (tileWidth + spacing));
    if (!force && order == m_shown && columns == m_columns) {
        return;
    }
    m_shown = order;
    m_columns = columns;
    for (ClassroomTile* tile : m_tiles) {
        grid->removeWidget(tile);
        tile->hide();
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        ClassroomTile* tile = m_tiles[static_cast<std::size_t>(order[k])];
        grid->addWidget(tile, static_cast<int>(k) / columns, static_cast<int>(k) % columns);
        tile->show();
    }
    // Tiles keep their size: the space left over goes right and below.
    for (int r = 0; r < grid->rowCount(); ++r) {
        grid->setRowStretch(r, 0);
    }
    for (int c = 0; c < grid->columnCount(); ++c) {
        grid->setColumnStretch(c, 0);
    }
    grid->setColumnStretch(columns, 1);
    const int rows = (static_cast<int>(order.size()) + columns - 1) / columns;
    grid->setRowStretch(rows, 1);
}

bool ClassroomWindow::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_ui->tilesArea->viewport() && event->type() == QEvent::Resize) {
        relayout();
    }
    return QWidget::eventFilter(watched, event);
}

std::vector<int> ClassroomWindow::selected() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < m_tiles.size(); ++i) {
        if (m_tiles[i]->isSelected()) {
            out.push_back(static_cast<int>(i));
        }
    }
    return out;
}

void ClassroomWindow::updateActions() {
    const bool any = !selected().empty();
    m_ui->injectButton->setEnabled(any);
    m_ui->clearButton->setEnabled(any);
    m_ui->holdAllButton->setEnabled(!m_roster.empty());
    m_ui->selectAllButton->setEnabled(!m_roster.empty());
}

void ClassroomWindow::startAction(const QString& what, const std::vector<int>& robots,
                                  const std::function<void(int)>& send) {
    m_action = Action{what, static_cast<int>(robots.size()), 0, {}};
    showStatus(m_ui->statusLabel, tr("%1: sent to %2 robots…").arg(what).arg(robots.size()),
               Tone::Pending);
    for (int robot : robots) {
        send(robot);
    }
}

void ClassroomWindow::inject() {
    const QVariantList fault = m_ui->faultCombo->currentData().toList();
    if (fault.size() != 2) {
        return;
    }
    const int address = fault[0].toInt();
    const auto value = static_cast<quint16>(fault[1].toUInt());
    startAction(m_ui->faultCombo->currentText(), selected(), [this, address, value](int robot) {
        m_watch.writeInstructorRegisters(robot, address, {value});
    });
}

void ClassroomWindow::clearFaults() {
    const auto [address, values] = clearedFaults();
    startAction(tr("Clear faults"), selected(),
                [this, address = address, values = values](int robot) {
                    m_watch.writeInstructorRegisters(robot, address, values);
                });
}

void ClassroomWindow::holdAll() {
    std::vector<int> all(m_roster.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = static_cast<int>(i);
    }
    startAction(tr("HOLD"), all,
                [this](int robot) { m_watch.writeInstructorCoil(robot, regs::kCoilHold, true); });
}

void ClassroomWindow::onWriteDone(int robot, bool ok, const QString& error) {
    if (m_action.pending == 0) {
        return;
    }
    --m_action.pending;
    if (ok) {
        ++m_action.done;
    } else {
        m_action.failures << QStringLiteral("%1: %2").arg(
            static_cast<std::size_t>(robot) < m_roster.size() ? m_roster[std::size_t(robot)].name
                                                              : QString::number(robot + 1),
            error);
    }
    if (m_action.pending > 0) {
        return;
    }
    if (m_action.failures.isEmpty()) {
        showStatus(m_ui->statusLabel,
                   tr("%1: done on %2 robots").arg(m_action.what).arg(m_action.done), Tone::Good);
    } else {
        showStatus(m_ui->statusLabel,
                   tr("%1: done on %2, failed on %3 (%4)")
                       .arg(m_action.what)
                       .arg(m_action.done)
                       .arg(m_action.failures.size())
                       .arg(m_action.failures.join(QStringLiteral("; "))),
                   Tone::Error);
    }
}

} // namespace deltalab::app
