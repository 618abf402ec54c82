#include <algorithm>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QSettings>
#include <QStandardPaths>
#include <QStyledItemDelegate>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/file_dialogs.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/core/point_csv.h>

#include "ui_position_window.h"

namespace deltalab::app {

namespace {

const QString kCsvFilter = QStringLiteral("Point lists (*.csv);;All files (*)");
const QString kDeltaLabFileType = QStringLiteral("DeltaLab point list (*.csv)");
const QString kOriginalFileType =
    QStringLiteral("Original tool's point list, P[n],a1,a2,a3,v1,v2,v3, (*.csv)");

QString toQString(const std::string& s) {
    return QString::fromStdString(s);
}

QString anglesText(const core::JointAngles& a) {
    return QStringLiteral("%1, %2, %3 deg")
        .arg(a[0], 0, 'f', 3)
        .arg(a[1], 0, 'f', 3)
        .arg(a[2], 0, 'f', 3);
}

/// Edits angles and speeds as text: whatever is typed stays in the editor (a spin box would
/// drop letters or a minus sign without a word), and the model refuses what is not a number
/// with the reason (PointTableModel::editRefused). A cell whose editor was opened but left
/// unchanged is not written back, so a value loaded with more decimals keeps its precision.
class PointCellDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override {
        if (!isNumber(index)) {
            return QStyledItemDelegate::createEditor(parent, option, index);
        }
        auto* line = new QLineEdit(parent);
        line->setFrame(false);
        line->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        return line;
    }

    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        if (auto* line = qobject_cast<QLineEdit*>(editor); line && isNumber(index)) {
            line->setText(index.data(Qt::DisplayRole).toString());
            return;
        }
        QStyledItemDelegate::setEditorData(editor, index);
    }

    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        if (auto* line = qobject_cast<QLineEdit*>(editor); line && isNumber(index)) {
            if (line->text() == index.data(Qt::DisplayRole).toString()) {
                return; // unchanged at the shown precision
            }
            model->setData(index, line->text(), Qt::EditRole);
            return;
        }
        QStyledItemDelegate::setModelData(editor, model, index);
    }

private:
    static bool isNumber(const QModelIndex& index) {
        return index.column() >= PointTableModel::A1 && index.column() <= PointTableModel::V3;
    }
};

} // namespace

PositionWindow::PositionWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(std::make_unique<Ui::PositionWindow>())
    , m_openChooser(openFileDialog())
    , m_saveChooser(saveFileTypeDialog())
    , m_unsavedQuestion(unsavedChangesDialog(
          tr("Position"), tr("The point table has unsaved changes. Save them?"))) {
    m_ui->setupUi(this);
    m_editTriggers = m_ui->tableView->editTriggers();

    PointTableModel& model = m_session.points();
    QTableView* view = m_ui->tableView;
    view->setModel(&model);
    view->setItemDelegate(new PointCellDelegate(view));
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    // One text line per point (the style's default row is half as tall again): more points
    // in view, like the original tool's grid.
    view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);

    connect(m_ui->openButton, &QPushButton::clicked, this, &PositionWindow::open);
    connect(m_ui->saveButton, &QPushButton::clicked, this, &PositionWindow::save);
    connect(m_ui->saveAsButton, &QPushButton::clicked, this, &PositionWindow::saveAs);
    connect(m_ui->addButton, &QPushButton::clicked, this, &PositionWindow::addPoint);
    connect(m_ui->deleteButton, &QPushButton::clicked, this, &PositionWindow::deleteSelected);
    connect(m_ui->moveUpButton, &QPushButton::clicked, this, &PositionWindow::moveSelectedUp);
    connect(m_ui->moveDownButton, &QPushButton::clicked, this, &PositionWindow::moveSelectedDown);
    connect(m_ui->touchUpButton, &QPushButton::clicked, this, &PositionWindow::touchUpSelected);
    connect(m_ui->goToButton, &QPushButton::clicked, this, &PositionWindow::goToSelected);
    connect(m_ui->sendButton, &QPushButton::clicked, this, &PositionWindow::send);
    connect(m_ui->pauseButton, &QPushButton::clicked, this, &PositionWindow::pauseReplay);
    connect(m_ui->resumeButton, &QPushButton::clicked, this, &PositionWindow::resumeReplay);
    connect(m_ui->stopButton, &QPushButton::clicked, this, &PositionWindow::stopReplay);

    // The model is shared (Control's "Save" appends to it too): follow every change.
    connect(&model, &QAbstractItemModel::rowsInserted, this, &PositionWindow::updateControls);
    connect(&model, &QAbstractItemModel::rowsRemoved, this, &PositionWindow::updateControls);
    connect(&model, &QAbstractItemModel::rowsMoved, this, &PositionWindow::updateControls);
    connect(&model, &QAbstractItemModel::modelReset, this, &PositionWindow::updateControls);
    connect(&model, &PointTableModel::modifiedChanged, this, &PositionWindow::updateFileLabel);
    connect(&model, &PointTableModel::editRefused, this,
            [this](const QString& reason) { setStatus(reason, true); });
    connect(view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &PositionWindow::updateControls);

    link::ReplayDriver& replay = m_session.replay();
    connect(&replay, &link::ReplayDriver::replayEvent, this, &PositionWindow::onReplayEvent);
    connect(&replay, &link::ReplayDriver::replayEnded, this, &PositionWindow::onReplayEnded);
    // Send and Go to are off while another source moves the robot, saying which.
    connect(&m_session.motion(), &link::MotionControl::motionOwnerChanged, this,
            [this](link::MotionSource owner, const QString& reason) {
                const bool other = owner != link::MotionSource::None &&
                                   owner != link::MotionSource::Replay &&
                                   !m_session.replay().engine().active();
                showMotionOwner(m_ui->statusLabel, other ? reason : QString());
                updateControls();
            });

    updateFileLabel();
    updateControls();
}

PositionWindow::~PositionWindow() = default;

void PositionWindow::setOpenFileChooser(FileChooser chooser) {
    m_openChooser = std::move(chooser);
}

void PositionWindow::setSaveFileChooser(FileChooser chooser) {
    m_saveChooser = [chooser = std::move(chooser)](QWidget* parent, const QString& caption,
                                                   const QString& dir, const QString& filter,
                                                   QString* selectedFilter) {
        *selectedFilter = kDeltaLabFileType;
        return chooser(parent, caption, dir, filter);
    };
}

void PositionWindow::setSaveFileTypeChooser(FileTypeChooser chooser) {
    m_saveChooser = std::move(chooser);
}

QString PositionWindow::deltaLabFileType() {
    return kDeltaLabFileType;
}

QString PositionWindow::originalFileType() {
    return kOriginalFileType;
}

void PositionWindow::setUnsavedChangesQuestion(UnsavedChangesQuestion question) {
    m_unsavedQuestion = std::move(question);
}

QString PositionWindow::statusText() const {
    return m_ui->statusLabel->text();
}

core::JointAngles PositionWindow::currentPose() const {
    const link::RobotFeedback& feedback = m_session.link().lastFeedback();
    if (m_session.link().state() == link::LinkState::Connected && feedback.hasActuals) {
        return feedback.anglesDeg;
    }
    return m_session.lastTarget();
}

// ---- files ----

bool PositionWindow::maybeSave() {
    return resolveUnsavedChanges(m_session.points().isModified(), m_unsavedQuestion, this,
                                 [this] { return save(); });
}

void PositionWindow::open() {
    openFile(
        this, [this] { return maybeSave(); }, m_openChooser, tr("Open point list"),
        startDirectory(), kCsvFilter, [this](const QString& path) { loadFile(path); });
}

bool PositionWindow::loadFile(const QString& path) {
    if (m_session.replay().engine().active()) {
        setStatus(tr("Stop the replay before loading another list."), true);
        return false;
    }
    const core::PointCsvReadResult result =
        core::PointCsv::read(QFile::encodeName(path).toStdString(), m_session.kinematics());
    if (!result.ok) {
        setStatus(toQString(result.error.toString()), true); // "file:line: reason"
        return false;
    }
    m_session.points().setPoints(result.points);
    m_currentFile = path;
    m_currentFormat = result.format; // Save keeps a file readable by the tool that wrote it
    rememberFile(path);
    updateFileLabel();
    QString status =
        tr("Loaded %n point(s) from %1", nullptr, static_cast<int>(result.points.size()))
            .arg(QDir::toNativeSeparators(path));
    if (result.skippedEmptyRows > 0) {
        status +=
            tr("; skipped %n empty row(s)", nullptr, static_cast<int>(result.skippedEmptyRows));
    }
    setStatus(status);
    return true;
}

bool PositionWindow::reopenLastFile() {
    const QString last = QSettings().value(settings::kLastPointFile).toString();
    if (last.isEmpty()) {
        return false;
    }
    const QString shown = QDir::toNativeSeparators(last);
    if (!QFileInfo::exists(last)) {
        setStatus(tr("The last session's point file %1 is no longer there: the table is empty.")
                      .arg(shown),
                  true);
        return false;
    }
    if (!loadFile(last)) {
        setStatus(tr("Could not reopen the last session's point file: %1").arg(statusText()), true);
        return false;
    }
    setStatus(tr("Reopened the last session's point file: %1").arg(statusText()));
    return true;
}

bool PositionWindow::save() {
    if (m_currentFile.isEmpty()) {
        return saveAs();
    }
    return saveToFile(m_currentFile, m_currentFormat);
}

bool PositionWindow::saveAs() {
    const QString suggestion = m_currentFile.isEmpty()
                                   ? QDir(startDirectory()).filePath(QStringLiteral("points.csv"))
                                   : m_currentFile;
    const QString types = kDeltaLabFileType + QStringLiteral(";;") + kOriginalFileType +
                          QStringLiteral(";;All files (*)");
    QString type =
        m_currentFormat == core::PointCsvFormat::Original ? kOriginalFileType : kDeltaLabFileType;
    QString path = m_saveChooser(this, tr("Save point list"), suggestion, types, &type);
    if (path.isEmpty()) {
        setStatus(tr("Not saved."));
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".csv");
    }
    return saveToFile(path, type == kOriginalFileType ? core::PointCsvFormat::Original
                                                      : core::PointCsvFormat::DeltaLab);
}

bool PositionWindow::saveToFile(const QString& path, core::PointCsvFormat format) {
    const core::PointList& points = m_session.points().points();
    const core::PointCsvWriteResult result = core::PointCsv::write(
        QFile::encodeName(path).toStdString(), points, m_session.kinematics(), format);
    if (!result.ok) {
        setStatus(toQString(result.error.toString()), true);
        return false;
    }
    m_currentFile = path;
    m_currentFormat = format;
    m_session.points().setModified(false);
    rememberFile(path);
    updateFileLabel();
    QString status = tr("Saved %n point(s) to %1", nullptr, static_cast<int>(points.size()))
                         .arg(QDir::toNativeSeparators(path));
    if (format == core::PointCsvFormat::Original) {
        status += tr(" in the original tool's format (labels become P[1], P[2], …)");
    }
    setStatus(status);
    return true;
}

QString PositionWindow::startDirectory() const {
    QString file = m_currentFile;
    if (file.isEmpty()) {
        const QSettings stored; // organization and application names are set by main()
        file = stored.value(settings::kLastPointFile).toString();
    }
    if (!file.isEmpty()) {
        const QFileInfo info(file);
        if (info.dir().exists()) {
            return info.absolutePath();
        }
    }
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

void PositionWindow::rememberFile(const QString& path) {
    QSettings stored;
    stored.setValue(settings::kLastPointFile, QFileInfo(path).absoluteFilePath());
}

void PositionWindow::updateFileLabel() {
    const QString name =
        m_currentFile.isEmpty() ? tr("untitled") : QFileInfo(m_currentFile).fileName();
    const bool modified = m_session.points().isModified();
    m_ui->fileLabel->setText(modified ? tr("%1 (modified)").arg(name) : name);
    m_ui->fileLabel->setToolTip(QDir::toNativeSeparators(m_currentFile));
}

// ---- editing ----

int PositionWindow::selectedRow() const {
    const QModelIndexList rows = m_ui->tableView->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.first().row();
}

void PositionWindow::selectRow(int row) {
    if (row >= 0 && row < m_session.points().rowCount()) {
        m_ui->tableView->selectRow(row);
        m_ui->tableView->scrollTo(m_session.points().index(row, 0));
    } else {
        m_ui->tableView->clearSelection();
    }
}

QString PositionWindow::labelOf(int row) const {
    return toQString(m_session.points().points()[static_cast<std::size_t>(row)].label);
}

void PositionWindow::addPoint() {
    const core::JointAngles pose = currentPose();
    const int row = m_session.points().appendPose(pose, Eigen::Vector3d::Zero());
    selectRow(row);
    setStatus(tr("%1 added: %2").arg(labelOf(row), anglesText(pose)));
}

void PositionWindow::deleteSelected() {
    const int row = selectedRow();
    if (row < 0) {
        return;
    }
    const QString label = labelOf(row);
    m_session.points().removeRow(row);
    selectRow(std::min(row, m_session.points().rowCount() - 1));
    setStatus(tr("%1 deleted").arg(label));
}

void PositionWindow::moveSelectedUp() {
    moveSelected(-1);
}

void PositionWindow::moveSelectedDown() {
    moveSelected(+1);
}

void PositionWindow::moveSelected(int delta) {
    const int row = selectedRow();
    if (row >= 0 && m_session.points().moveRow(row, delta)) {
        selectRow(row + delta);
    }
}

void PositionWindow::touchUpSelected() {
    const int row = selectedRow();
    if (row < 0) {
        return;
    }
    const core::JointAngles pose = currentPose();
    m_session.points().touchUp(row, pose);
    setStatus(tr("%1 touched up: %2").arg(labelOf(row), anglesText(pose)));
}

void PositionWindow::goToSelected() {
    const int row = selectedRow();
    if (row < 0) {
        return;
    }
    const core::TaughtPoint point = m_session.points().points()[static_cast<std::size_t>(row)];
    const QString label = toQString(point.label);
    if (m_session.link().state() != link::LinkState::Connected) {
        setStatus(tr("%1 not sent: not connected to a robot").arg(label), true);
        return;
    }
    if (const QString busy = m_session.jogRefusal(); !busy.isEmpty()) {
        setStatus(tr("%1 not sent: %2").arg(label, busy), true);
        return;
    }
    const core::FkResult fk = m_session.sendJointTarget(point.anglesDeg, point.speedsDegPerS);
    if (!fk.ok()) {
        setStatus(tr("%1 not sent: %2").arg(label, toQString(m_session.kinematics().describe(fk))),
                  true);
        return;
    }
    setStatus(tr("Moving to %1 (%2)").arg(label, anglesText(point.anglesDeg)));
}

// ---- replay ----

void PositionWindow::send() {
    const core::PointList& points = m_session.points().points();
    core::ReplayOptions options;
    options.loops = static_cast<unsigned>(m_ui->loopsSpinBox->value());
    options.autoResume = false; // a lost link pauses; the student resumes when it is back
    const int rows = static_cast<int>(points.size());
    m_ui->progressBar->setRange(0, std::max(1, options.loops == core::ReplayOptions::kForever
                                                   ? rows
                                                   : rows * static_cast<int>(options.loops)));
    m_ui->progressBar->setValue(0);
    m_linkWasLost = false;
    m_lastReached.clear();

    const core::ReplayResult result =
        m_session.replay().start(points, m_session.kinematics(), options);
    switch (result) {
    case core::ReplayResult::Ok: break;
    case core::ReplayResult::LinkDown:
        setStatus(tr("Not sent: not connected to a robot"), true);
        break;
    case core::ReplayResult::EmptyList: setStatus(tr("Not sent: the table is empty"), true); break;
    case core::ReplayResult::InvalidState:
        setStatus(tr("Not sent: a replay is already running"), true);
        break;
    case core::ReplayResult::InvalidPoint:
        // The engine reported Failed (status line and selection set in onReplayEvent/Ended).
        break;
    case core::ReplayResult::Busy:
        setStatus(tr("Not sent: %1").arg(m_session.motion().refusal(link::MotionSource::Replay)),
                  true);
        break;
    }
    updateControls();
}

void PositionWindow::pauseReplay() {
    m_session.replay().pause();
    if (m_session.replay().engine().state() == core::ReplayState::Pausing) {
        setStatus(tr("Pausing: the robot finishes the move to row %1")
                      .arg(m_session.replay().engine().currentRow() + 1));
    }
    updateControls();
}

void PositionWindow::resumeReplay() {
    if (m_session.replay().resume() == core::ReplayResult::LinkDown) {
        setStatus(tr("Cannot resume: the link to the robot is down"), true);
    }
    updateControls();
}

void PositionWindow::stopReplay() {
    m_session.replay().stop();
    updateControls();
}

void PositionWindow::onReplayEvent(const core::ReplayEvent& event) {
    using core::ReplayEventType;
    PointTableModel& model = m_session.points();
    const int row = static_cast<int>(event.row);
    const QString text = toQString(event.describe());
    switch (event.type) {
    case ReplayEventType::PointSent:
        model.setActiveRow(row);
        setStatus(m_lastReached.isEmpty()
                      ? tr("Moving to %1 (%2)").arg(toQString(event.label), text)
                      : tr("%1; moving to %2").arg(m_lastReached, toQString(event.label)));
        break;
    case ReplayEventType::PointAccepted: break;
    case ReplayEventType::PointReached: {
        m_lastReached = text; // "row k of n reached"
        const int rows = static_cast<int>(event.rowCount);
        const int done = event.loops == core::ReplayOptions::kForever
                             ? row + 1
                             : static_cast<int>(event.loop - 1) * rows + row + 1;
        m_ui->progressBar->setValue(std::min(done, m_ui->progressBar->maximum()));
        setStatus(text);
        break;
    }
    case ReplayEventType::Paused:
        setStatus(m_linkWasLost ? tr("Link restored; %1. Resume continues.").arg(text)
                                : tr("%1. Resume continues.").arg(text));
        m_linkWasLost = false;
        break;
    case ReplayEventType::Resumed: setStatus(text); break;
    case ReplayEventType::LinkLost:
        m_linkWasLost = true;
        setStatus(tr("%1: the replay is paused until the link is back").arg(text), true);
        break;
    case ReplayEventType::LinkRestored: setStatus(text); break;
    case ReplayEventType::Failed: selectRow(row); break;
    case ReplayEventType::Finished:
    case ReplayEventType::Stopped: break; // replayEnded follows with the sentence
    }
    updateControls();
}

void PositionWindow::onReplayEnded(bool ok, const QString& message) {
    m_session.points().setActiveRow(-1);
    if (ok) {
        m_ui->progressBar->setValue(m_ui->progressBar->maximum());
        setStatus(m_lastReached.isEmpty() ? tr("Replay finished")
                                          : tr("Replay finished: %1").arg(m_lastReached));
    } else {
        if (m_session.replay().engine().state() == core::ReplayState::Failed) {
            setStatus(tr("Replay failed: %1").arg(message), true);
        } else {
            // "stopped at row k" (the user) or "row k was not reached in N ms" (the timeout)
            setStatus(tr("Replay %1").arg(message), !message.startsWith(QLatin1String("stopped")));
        }
    }
    updateControls();
}

void PositionWindow::updateControls() {
    const core::ReplayEngine& engine = m_session.replay().engine();
    const core::ReplayState state = engine.state();
    const bool active = engine.active();
    const bool editable = !active;
    const int row = selectedRow();
    const int rows = m_session.points().rowCount();

    m_ui->openButton->setEnabled(editable);
    m_ui->addButton->setEnabled(editable);
    m_ui->deleteButton->setEnabled(editable && row >= 0);
    m_ui->moveUpButton->setEnabled(editable && row > 0);
    m_ui->moveDownButton->setEnabled(editable && row >= 0 && row < rows - 1);
    m_ui->touchUpButton->setEnabled(editable && row >= 0);
    // Go to is a jog; Send starts the replay: each only while no other source moves the robot.
    const QString jogBusy = m_session.jogRefusal();
    const QString replayBusy = m_session.motion().refusal(link::MotionSource::Replay);
    m_ui->goToButton->setEnabled(editable && row >= 0 && jogBusy.isEmpty());
    showBusyReason(m_ui->goToButton, jogBusy);
    m_ui->sendButton->setEnabled(editable && rows > 0 && replayBusy.isEmpty());
    showBusyReason(m_ui->sendButton, replayBusy);
    m_ui->loopsSpinBox->setEnabled(editable);
    m_ui->pauseButton->setEnabled(state == core::ReplayState::Running);
    m_ui->resumeButton->setEnabled(state == core::ReplayState::Pausing ||
                                   state == core::ReplayState::Paused);
    m_ui->stopButton->setEnabled(active);
    m_ui->tableView->setEditTriggers(editable ? m_editTriggers : QAbstractItemView::NoEditTriggers);
}

void PositionWindow::setStatus(const QString& text, bool error) {
    showStatus(m_ui->statusLabel, text, error);
}

} // namespace deltalab::app
