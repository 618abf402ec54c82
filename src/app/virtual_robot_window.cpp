#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QTime>

#include <deltalab/app/cell_panel.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/robot_status_panel.h>
#include <deltalab/app/status_line.h>
#include <deltalab/app/virtual_robot_window.h>
#include <deltalab/core/register_map.h>

#include "form.h"
#include "register_link.h"
#include "ui_virtual_robot_window.h"

namespace deltalab::app {

namespace regs = core::regs;

namespace {

/// The editors take any number: the robot decides what it accepts.
constexpr double kEditorLimit = 1e6;

const QString kChangedStyle = QStringLiteral("background: #fff2b3;");
const QString kRefusedStyle = QStringLiteral("background: #ffc8c8;");

/// Grid columns: label, joint 1..3 (or the single value), unit.
constexpr int kLabelColumn = 0;
constexpr int kValueColumn = 1;
constexpr int kUnitColumn = 4;

QString refusalText(int exceptionCode, const QString& error) {
    switch (exceptionCode) {
    case 0:
        // Timeout or link lost: the write may or may not have landed; the re-read tells.
        return QObject::tr("%1 (not confirmed; read back to see what the robot holds)").arg(error);
    case 2: return QObject::tr("not writable on this robot (exception 02, %1)").arg(error);
    case 3: return QObject::tr("the robot refuses this value (exception 03, %1)").arg(error);
    default:
        return QObject::tr("exception %1: %2")
            .arg(exceptionCode, 2, 10, QLatin1Char('0'))
            .arg(error);
    }
}

QString text(const char* utf8) {
    return QString::fromUtf8(utf8);
}

/// A row's meaning as a tooltip: a sentence.
QString tooltipOf(const regs::RegisterInfo& row) {
    QString tip = text(row.meaning);
    if (!tip.isEmpty()) {
        tip[0] = tip[0].toUpper();
    }
    return tip;
}

/// How a value the panel does not edit reads: its choice, what 0 means, or number and unit.
QString format(const regs::RegisterInfo& row, double value) {
    const double whole = std::round(value);
    if (whole == value && std::abs(value) < 65536) {
        const std::string name = row.choice(static_cast<int>(whole));
        if (!name.empty()) {
            return QString::fromStdString(name);
        }
    }
    const QString number = QString::number(value, 'g', std::max(row.decimals, 4));
    return *row.unit ? QStringLiteral("%1 %2").arg(number, text(row.unit)) : number;
}

/// Bits a register of flags has: enough for its largest value.
int bitCount(const regs::RegisterInfo& row) {
    int bits = 0;
    while (bits < 16 && static_cast<double>(1 << bits) <= row.limits.hi) {
        ++bits;
    }
    return bits;
}

/// A uint16 that is only off or on is a check box.
bool isOnOff(const regs::RegisterInfo& row) {
    return row.type == regs::Type::UInt16 && row.limits.lo == 0 && row.limits.hi == 1;
}

void addHeaderRow(QGridLayout* grid, int row) {
    for (int k = 0; k < 3; ++k) {
        auto* label = new QLabel(QObject::tr("Joint %1").arg(k + 1));
        label->setAlignment(Qt::AlignCenter);
        grid->addWidget(label, row, kValueColumn + k);
    }
}

void addLabels(QGridLayout* grid, int row, const regs::RegisterInfo& info) {
    grid->addWidget(new QLabel(text(info.name)), row, kLabelColumn);
    if (*info.unit) {
        grid->addWidget(new QLabel(text(info.unit)), row, kUnitColumn);
    }
}

} // namespace

VirtualRobotWindow::VirtualRobotWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(setUpForm<::Ui::VirtualRobotWindow>(this)) {
    // Each motor has a tab of its own, as in the original lab's panel.
    const PageGrid pages[] = {
        {regs::Page::Status, m_ui->statusGrid, 0}, {regs::Page::Mass, m_ui->massGrid, 0},
        {regs::Page::Motor, m_ui->motor1Grid, 1},  {regs::Page::Motor, m_ui->motor2Grid, 2},
        {regs::Page::Motor, m_ui->motor3Grid, 3},  {regs::Page::Pid, m_ui->pidGrid, 0},
        {regs::Page::Faults, m_ui->faultsGrid, 0},
    };
    std::vector<const regs::RegisterInfo*> shown;
    for (const PageGrid& p : pages) {
        const auto rows = buildPage(p);
        shown.insert(shown.end(), rows.begin(), rows.end());
    }
    // Reads do not cross a reserved block: a robot without the later ones still shows the rest.
    m_spans = regs::spansOf(shown, 2);
    buildInstructorControls();
    // Below the Status tab's parameters: the joint speeds and local control, live.
    m_statusPanel = new RobotStatusPanel(m_session, m_ui->statusPage);
    m_ui->statusLayout->insertWidget(1, m_statusPanel);
    // The work cell is not a parameter page: its own panel, on its own tab.
    m_ui->tabs->addTab(new CellPanel(m_session, this), tr("Cell"));

    connect(m_ui->reloadButton, &QPushButton::clicked, this, &VirtualRobotWindow::reload);
    connect(m_ui->revertButton, &QPushButton::clicked, this, &VirtualRobotWindow::revert);
    connect(m_ui->applyButton, &QPushButton::clicked, this, &VirtualRobotWindow::apply);
    connect(m_ui->applyFaultsButton, &QPushButton::clicked, this,
            &VirtualRobotWindow::applyEmbeddedFaults);
    connect(&m_session, &RobotSession::embeddedRequestFinished, this,
            &VirtualRobotWindow::onEmbeddedRequestFinished);

    link::RobotLink& robotLink = m_session.link();
    connectRegisterReplies(robotLink, this, &VirtualRobotWindow::onLinkStateChanged,
                           &VirtualRobotWindow::onHoldingRegistersRead,
                           &VirtualRobotWindow::onHoldingRegistersWritten);
    onLinkStateChanged(robotLink.state());
}

VirtualRobotWindow::~VirtualRobotWindow() = default;

// ---- the pages, from the register table ----

std::vector<const regs::RegisterInfo*> VirtualRobotWindow::buildPage(const PageGrid& p) {
    QGridLayout* grid = p.grid;
    std::vector<const regs::RegisterInfo*> rows;
    for (const regs::RegisterInfo* r : regs::rowsOf(p.page)) {
        if (p.joint == 0 || r->joint == p.joint) {
            rows.push_back(r);
        }
    }
    auto editable = [](const regs::RegisterInfo* r) { return r->writable(regs::Writer::Student); };
    int gridRow = 0;
    // What the robot reports (or an instructor sets) first, then the editors.
    for (const regs::RegisterInfo* r : rows) {
        if (!editable(r)) {
            addReadOnly(grid, gridRow++, *r);
        }
    }
    // One joint's page (a motor's) has one column; the others a column per joint.
    const bool perJoint =
        p.joint == 0 && std::any_of(rows.begin(), rows.end(), [&](const regs::RegisterInfo* r) {
            return editable(r) && (r->joint != 0 || r->type == regs::Type::Bits);
        });
    if (perJoint) {
        addHeaderRow(grid, gridRow++);
    }
    // The joints of one per-joint value share a grid row, a column each.
    std::map<std::string, int> rowOfName;
    for (const regs::RegisterInfo* r : rows) {
        if (!editable(r)) {
            continue;
        }
        int at = gridRow;
        const auto known = rowOfName.find(r->name);
        if (r->joint != 0 && known != rowOfName.end()) {
            at = known->second;
        } else {
            rowOfName[r->name] = at;
            addLabels(grid, at, *r);
            ++gridRow;
        }
        addEditor(grid, at, perJoint ? kValueColumn + std::max(r->joint, 1) - 1 : kValueColumn, *r);
    }
    grid->setColumnStretch(kUnitColumn + 1, 1);
    return rows;
}

void VirtualRobotWindow::addEditor(QGridLayout* grid, int row, int column,
                                   const regs::RegisterInfo& info) {
    Field f;
    f.row = &info;
    const int address = info.address;
    const QString tip = tooltipOf(info);
    auto edited = [this, address] {
        if (Field* field = fieldAt(address)) {
            onEdited(*field);
        }
    };
    if (info.type == regs::Type::Bits || isOnOff(info)) {
        const int bits = info.type == regs::Type::Bits ? bitCount(info) : 1;
        for (int k = 0; k < bits; ++k) {
            auto* box = new QCheckBox(tr("on"));
            box->setObjectName(bits == 1 ? QStringLiteral("par%1").arg(address)
                                         : QStringLiteral("par%1_%2").arg(address).arg(k + 1));
            box->setToolTip(tip);
            grid->addWidget(box, row, column + k);
            connect(box, &QCheckBox::toggled, this, edited);
            f.bits.push_back(box);
        }
    } else {
        auto* spin = new QDoubleSpinBox;
        spin->setObjectName(QStringLiteral("par%1").arg(address));
        spin->setDecimals(info.type == regs::Type::Float ? info.decimals : 0);
        spin->setRange(-kEditorLimit, kEditorLimit);
        spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        spin->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        spin->setToolTip(tip);
        grid->addWidget(spin, row, column);
        connect(spin, &QDoubleSpinBox::valueChanged, this, edited);
        f.spin = spin;
    }
    m_fields.push_back(std::move(f));
}

void VirtualRobotWindow::addReadOnly(QGridLayout* grid, int row, const regs::RegisterInfo& info) {
    auto* value = new QLabel(QStringLiteral("—"));
    value->setObjectName(QStringLiteral("par%1").arg(info.address));
    value->setToolTip(tooltipOf(info));
    grid->addWidget(new QLabel(text(info.name)), row, kLabelColumn);
    grid->addWidget(value, row, kValueColumn, 1, 3);
    m_readOnly.push_back(ReadOnly{&info, value});
}

void VirtualRobotWindow::buildInstructorControls() {
    // The instructor may set, on the embedded robot, the fault rows the model holds.
    QGridLayout* grid = m_ui->embeddedFaultsGrid;
    int gridRow = 0;
    for (const regs::RegisterInfo* r : regs::rowsOf(regs::Page::Faults)) {
        if (r->writer != regs::Writer::Instructor || !r->set) {
            continue;
        }
        InstructorField f;
        f.row = r;
        QWidget* editor = nullptr;
        if (r->choices) {
            f.combo = new QComboBox;
            for (int v = 0; v <= static_cast<int>(r->limits.hi); ++v) {
                f.combo->addItem(QString::fromStdString(r->choice(v)));
            }
            editor = f.combo;
        } else {
            f.spin = new QDoubleSpinBox;
            f.spin->setRange(std::max(r->limits.lo, 0.0), std::min(r->limits.hi, 10.0));
            f.spin->setDecimals(r->decimals);
            f.spin->setSingleStep(0.01);
            if (*r->unit) {
                f.spin->setSuffix(QStringLiteral(" %1").arg(text(r->unit)));
            }
            editor = f.spin;
        }
        editor->setObjectName(QStringLiteral("instructor%1").arg(r->address));
        editor->setToolTip(tooltipOf(*r));
        grid->addWidget(new QLabel(text(r->name)), gridRow, 0);
        grid->addWidget(editor, gridRow++, 1);
        m_instructor.push_back(f);
    }
}

VirtualRobotWindow::Field* VirtualRobotWindow::fieldAt(int address) {
    for (Field& f : m_fields) {
        if (f.row->address == address) {
            return &f;
        }
    }
    return nullptr;
}

const VirtualRobotWindow::Field* VirtualRobotWindow::fieldAt(int address) const {
    return const_cast<VirtualRobotWindow*>(this)->fieldAt(address);
}

// ---- editors ----

double VirtualRobotWindow::editorValue(const Field& f) const {
    if (f.spin) {
        return f.spin->value();
    }
    int word = 0;
    for (std::size_t k = 0; k < f.bits.size(); ++k) {
        word |= f.bits[k]->isChecked() ? 1 << k : 0;
    }
    return word;
}

void VirtualRobotWindow::setEditor(Field& f, double value) {
    const bool wasLoading = m_loading;
    m_loading = true;
    if (f.spin) {
        f.spin->setValue(value);
    } else {
        const auto word = static_cast<int>(std::lround(value));
        for (std::size_t k = 0; k < f.bits.size(); ++k) {
            f.bits[k]->setChecked(((word >> k) & 1) != 0);
        }
    }
    m_loading = wasLoading;
}

bool VirtualRobotWindow::isChanged(const Field& f) const {
    if (!f.robot || !f.edited) {
        return false;
    }
    if (f.row->type == regs::Type::Float) {
        // Compared as the float the robot holds: a value the editor only rounded is unchanged.
        return static_cast<float>(editorValue(f)) != static_cast<float>(*f.robot);
    }
    return std::lround(editorValue(f)) != std::lround(*f.robot);
}

int VirtualRobotWindow::changedCount() const {
    int n = 0;
    for (const Field& f : m_fields) {
        n += isChanged(f) ? 1 : 0;
    }
    return n;
}

void VirtualRobotWindow::onEdited(Field& f) {
    if (m_loading) {
        return;
    }
    f.edited = true;
    f.refused.clear();
    markField(f);
    updateControls();
}

void VirtualRobotWindow::markField(const Field& f) {
    const QString style = !f.refused.isEmpty() ? kRefusedStyle
                          : isChanged(f)       ? kChangedStyle
                                               : QString();
    const QString tip = f.refused.isEmpty() ? tooltipOf(*f.row) : tr("Refused: %1").arg(f.refused);
    if (f.spin) {
        f.spin->setStyleSheet(style.isEmpty() ? QString()
                                              : QStringLiteral("QDoubleSpinBox { %1 }").arg(style));
        f.spin->setToolTip(tip);
    } else {
        for (QCheckBox* box : f.bits) {
            box->setStyleSheet(style.isEmpty() ? QString()
                                               : QStringLiteral("QCheckBox { %1 }").arg(style));
            box->setToolTip(tip);
        }
    }
}

std::optional<double> VirtualRobotWindow::registerValue(const regs::RegisterInfo& row) const {
    const auto first = m_registers.find(row.address);
    if (first == m_registers.end()) {
        return std::nullopt;
    }
    if (row.type != regs::Type::Float) {
        return first->second;
    }
    const auto second = m_registers.find(row.address + 1);
    if (second == m_registers.end()) {
        return std::nullopt;
    }
    return static_cast<double>(
        regs::decodeFloat(first->second, second->second, m_session.link().settings().wordOrder));
}

std::optional<double> VirtualRobotWindow::robotValue(int address) const {
    if (const Field* f = fieldAt(address)) {
        return f->robot;
    }
    for (const ReadOnly& r : m_readOnly) {
        if (r.row->address == address) {
            return registerValue(*r.row);
        }
    }
    return std::nullopt;
}

QDoubleSpinBox* VirtualRobotWindow::editor(int address) const {
    const Field* f = fieldAt(address);
    return f ? f->spin : nullptr;
}

// ---- reading ----

void VirtualRobotWindow::onLinkStateChanged(link::LinkState state) {
    if (state == link::LinkState::Connected) {
        if (m_session.link().mapSupport() == link::MapSupport::Original) {
            setAvailability(
                Availability::Unavailable,
                tr("Unavailable: this robot offers only the original lab robot's registers "
                   "(holding 0–5, coils 0–2), so it has no parameters to show. The panel works "
                   "with the embedded robot and any deltasim."));
            return;
        }
        reload();
        return;
    }
    // The link answers every outstanding request (ok = false); none of them matters now.
    m_reads.clear();
    m_writes.clear();
    m_chunks.clear();
    m_embeddedRequest = 0;
    setAvailability(Availability::NotConnected,
                    tr("Not connected: connect to the embedded robot or a deltasim "
                       "(Communication)."));
}

void VirtualRobotWindow::reload() {
    link::RobotLink& robotLink = m_session.link();
    if (robotLink.state() != link::LinkState::Connected ||
        robotLink.mapSupport() != link::MapSupport::Extended || !m_reads.empty()) {
        return;
    }
    m_chunks.clear();
    m_readErrors.clear();
    for (const regs::Span& span : m_spans) {
        m_reads[robotLink.readHoldingRegisters(span.first, span.count)] = span.first;
    }
    if (m_availability != Availability::Available) {
        setAvailability(Availability::Reading, tr("Reading the robot's parameters…"));
    }
    updateControls();
}

void VirtualRobotWindow::onHoldingRegistersRead(quint64 requestId, const QVector<quint16>& values,
                                                bool ok, const QString& error) {
    const auto it = m_reads.find(requestId);
    if (it == m_reads.end()) {
        return; // someone else's read, or one this window no longer waits for
    }
    const int first = it->second;
    m_reads.erase(it);
    if (ok) {
        m_chunks[first] = values;
    } else {
        m_readErrors[first] = error;
    }
    if (m_reads.empty()) {
        finishRead();
    }
}

void VirtualRobotWindow::finishRead() {
    // The first span (the PID gains, the motor…) must be there; the others may be missing on a
    // robot with a smaller block.
    const regs::Span& required = m_spans.front();
    const auto params = m_chunks.find(required.first);
    if (params == m_chunks.end() || params->second.size() != required.count) {
        const QString why = m_readErrors.count(required.first) != 0 ? m_readErrors[required.first]
                                                                    : tr("short answer");
        setAvailability(Availability::Unavailable,
                        tr("Unavailable: this robot has no virtual-robot parameters at holding "
                           "%1–%2 (%3). The panel works with the embedded robot and any deltasim.")
                            .arg(required.first)
                            .arg(required.first + required.count - 1)
                            .arg(why));
        return;
    }
    m_registers.clear();
    for (const auto& [start, words] : m_chunks) {
        for (qsizetype i = 0; i < words.size(); ++i) {
            m_registers[start + static_cast<int>(i)] = words[i];
        }
    }
    // A server with the extension map whose registers 100… are not ours reads all zero there;
    // a DeltaLab robot's motor constants are positive.
    bool allZero = true;
    for (const regs::RegisterInfo* r : regs::rowsOf(regs::Page::Motor)) {
        const std::optional<double> v = registerValue(*r);
        allZero = allZero && (!v || *v == 0.0);
    }
    if (allZero) {
        setAvailability(Availability::Unavailable,
                        tr("Unavailable: the motor constants read as zero, so registers 100… of "
                           "this robot are not a DeltaLab parameter block."));
        return;
    }

    for (Field& f : m_fields) {
        f.robot = registerValue(*f.row);
        // A refused entry stays where the user can see and correct it.
        if (f.robot && f.refused.isEmpty()) {
            setEditor(f, *f.robot);
            f.edited = false;
        }
        markField(f);
    }
    showReadOnly();
    const link::LinkSettings& s = m_session.link().settings();
    const QString robot = m_session.usingEmbedded()
                              ? tr("the embedded virtual robot")
                              : tr("the robot at %1:%2").arg(s.host).arg(s.port);
    setAvailability(Availability::Available,
                    tr("Parameters of %1, read at %2.")
                        .arg(robot, QTime::currentTime().toString(QStringLiteral("HH:mm:ss"))));
    emit parametersRead();
}

void VirtualRobotWindow::showReadOnly() {
    QString why = tr("short answer");
    if (!m_readErrors.empty()) {
        why = m_readErrors.begin()->second;
    }
    for (const ReadOnly& r : m_readOnly) {
        const std::optional<double> v = registerValue(*r.row);
        r.label->setText(v ? format(*r.row, *v) : tr("— (not reported: %1)").arg(why));
    }
    // The instructor's controls start from what the robot has.
    if (m_embeddedRequest == 0) {
        for (const InstructorField& f : m_instructor) {
            const std::optional<double> v = registerValue(*f.row);
            if (!v) {
                continue;
            }
            if (f.combo) {
                f.combo->setCurrentIndex(
                    std::clamp(static_cast<int>(std::lround(*v)), 0, f.combo->count() - 1));
            } else {
                f.spin->setValue(*v);
            }
        }
    }
}

// ---- writing ----

void VirtualRobotWindow::apply() {
    if (m_availability != Availability::Available || isBusy()) {
        return;
    }
    link::RobotLink& robotLink = m_session.link();
    const regs::WordOrder order = robotLink.settings().wordOrder;
    m_written = 0;
    m_refused = 0;
    for (Field& f : m_fields) {
        if (!isChanged(f)) {
            continue;
        }
        QVector<quint16> words;
        if (f.row->type == regs::Type::Float) {
            const auto w = regs::encodeFloat(static_cast<float>(editorValue(f)), order);
            words = {w[0], w[1]};
        } else {
            words = {static_cast<quint16>(std::lround(editorValue(f)))};
        }
        f.refused.clear();
        m_writes[robotLink.writeHoldingRegisters(f.row->address, words)] = f.row->address;
    }
    if (m_writes.empty()) {
        setStatus(tr("Nothing to apply: no field differs from the robot."));
        return;
    }
    setStatus(tr("Writing %n parameter(s)…", nullptr, static_cast<int>(m_writes.size())));
    updateControls();
}

void VirtualRobotWindow::onHoldingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                                   const QString& error) {
    const auto it = m_writes.find(requestId);
    if (it == m_writes.end()) {
        return;
    }
    Field* f = fieldAt(it->second);
    m_writes.erase(it);
    if (ok) {
        ++m_written;
    } else {
        ++m_refused;
        if (f) {
            f->refused = refusalText(exceptionCode, error);
            markField(*f);
        }
    }
    if (!m_writes.empty()) {
        return;
    }
    if (m_refused == 0) {
        setStatus(tr("Applied %n parameter(s).", nullptr, m_written));
    } else {
        QStringList why;
        for (const Field& field : m_fields) {
            if (!field.refused.isEmpty()) {
                why << tr("%1: %2").arg(QString::fromStdString(field.row->label()), field.refused);
            }
        }
        setStatus(tr("%1 of %2 refused. %3")
                      .arg(m_refused)
                      .arg(m_written + m_refused)
                      .arg(why.join(QStringLiteral("; "))),
                  true);
    }
    emit applyFinished(m_written, m_refused);
    reload();
}

void VirtualRobotWindow::revert() {
    for (Field& f : m_fields) {
        f.refused.clear();
        f.edited = false;
        if (f.robot) {
            setEditor(f, *f.robot);
        }
        markField(f);
    }
    setStatus({});
    updateControls();
}

void VirtualRobotWindow::applyEmbeddedFaults() {
    if (!m_session.hasEmbeddedRobot() || !m_session.usingEmbedded()) {
        setStatus(tr("Faults can be changed here only on the embedded robot; start a deltasim "
                     "with the fault flags instead."),
                  true);
        return;
    }
    std::vector<std::pair<std::uint16_t, double>> values;
    for (const InstructorField& f : m_instructor) {
        values.emplace_back(f.row->address, f.combo ? static_cast<double>(f.combo->currentIndex())
                                                    : f.spin->value());
    }
    m_embeddedRequest = m_session.setEmbeddedValues(values);
    updateControls();
}

void VirtualRobotWindow::onEmbeddedRequestFinished(quint64 requestId, const QString& error) {
    if (requestId != m_embeddedRequest) {
        return;
    }
    m_embeddedRequest = 0;
    if (error.isEmpty()) {
        setStatus(tr("Faults of the embedded robot set."));
    } else {
        setStatus(tr("The embedded robot refused the faults: %1").arg(error), true);
    }
    reload(); // the fault registers show what the robot has now
    updateControls();
}

// ---- state ----

void VirtualRobotWindow::setAvailability(Availability availability, const QString& text) {
    m_availability = availability;
    m_ui->availabilityLabel->setText(text);
    m_ui->availabilityLabel->setStyleSheet(
        availability == Availability::Unavailable ? toneStyle(Tone::Error) : QString());
    updateControls();
}

void VirtualRobotWindow::updateControls() {
    const bool available = m_availability == Availability::Available;
    for (QWidget* page : {m_ui->statusPage, m_ui->massPage, m_ui->motor1Page, m_ui->motor2Page,
                          m_ui->motor3Page, m_ui->pidPage}) {
        page->setEnabled(available);
    }
    bool anyRefused = false;
    for (const Field& f : m_fields) {
        anyRefused = anyRefused || !f.refused.isEmpty();
    }
    const int changed = changedCount();
    m_ui->applyButton->setEnabled(available && !isBusy() && changed > 0);
    m_ui->revertButton->setEnabled(available && (changed > 0 || anyRefused));
    m_ui->reloadButton->setEnabled(m_session.link().state() == link::LinkState::Connected &&
                                   m_session.link().mapSupport() == link::MapSupport::Extended &&
                                   m_reads.empty());
    m_ui->embeddedFaultsGroup->setEnabled(available && m_session.usingEmbedded() &&
                                          m_session.hasEmbeddedRobot() && m_embeddedRequest == 0);
    m_ui->applyButton->setText(changed > 0 ? tr("Apply (%1)").arg(changed) : tr("Apply"));
}

void VirtualRobotWindow::setStatus(const QString& text, bool error) {
    showStatus(m_ui->statusLabel, text, error);
}

QString VirtualRobotWindow::statusText() const {
    return m_ui->statusLabel->text();
}

QString VirtualRobotWindow::availabilityText() const {
    return m_ui->availabilityLabel->text();
}

} // namespace deltalab::app
