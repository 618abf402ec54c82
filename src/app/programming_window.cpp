#include <filesystem>

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QListWidget>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QTableWidget>
#include <QTextBlock>

#include <deltalab/app/code_editor.h>
#include <deltalab/app/point_table_model.h>
#include <deltalab/app/programming_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/app/tp_highlighter.h>
#include <deltalab/core/tp_checker.h>
#include <deltalab/core/tp_parser.h>
#include <deltalab/core/tp_printer.h>
#include <deltalab/link/program_driver.h>

#include "ui_programming_window.h"

namespace deltalab::app {

namespace {

const QString kLsFilter = QStringLiteral("TP programs (*.ls *.LS);;All files (*)");
constexpr int kCheckDelayMs = 300;      ///< re-check this long after the last keystroke [ms]
constexpr int kRegisterRefreshMs = 200; ///< register table refresh while running [ms]
const QColor kRunningLineColor(0xd7, 0xf0, 0xd8);
const QColor kErrorLineColor(0xfb, 0xdc, 0xdc);
const QColor kProblemColor(0xd3, 0x2f, 0x2f);
const QColor kNoteColor(0x6a, 0x73, 0x7d);

std::optional<std::filesystem::path> programFile(const QString& folder, const std::string& name) {
    const QDir dir(folder);
    for (const QFileInfo& f :
         dir.entryInfoList({QStringLiteral("*.ls"), QStringLiteral("*.LS")}, QDir::Files)) {
        if (f.completeBaseName().compare(QString::fromStdString(name), Qt::CaseInsensitive) == 0) {
            return std::filesystem::path(f.absoluteFilePath().toStdString());
        }
    }
    return std::nullopt;
}

QString positionRegisterText(const core::tp::PositionRegister& pr) {
    QStringList parts;
    const char* names[] = {"J1", "J2", "J3"};
    const char* cart[] = {"X", "Y", "Z"};
    for (std::size_t i = 0; i < 3; ++i) {
        parts << QStringLiteral("%1 %2")
                     .arg(QLatin1String(pr.joint ? names[i] : cart[i]))
                     .arg(pr.values[i], 0, 'f', 1);
    }
    return parts.join(QStringLiteral("  "));
}

} // namespace

ProgrammingWindow::ProgrammingWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(std::make_unique<Ui::ProgrammingWindow>())
    , m_driver(std::make_unique<link::ProgramDriver>(session.motion(), session.kinematics()))
    , m_openChooser(openFileDialog())
    , m_saveChooser(saveFileDialog())
    , m_unsavedQuestion(unsavedChangesDialog(tr("Programming"),
                                             tr("The program has unsaved changes. Save them?"))) {
    m_ui->setupUi(this);
    m_editor = new CodeEditor(m_ui->editorHost);
    m_editor->setObjectName(QStringLiteral("editor"));
    m_ui->editorLayout->addWidget(m_editor);
    m_highlighter = new TpHighlighter(m_editor->document());
    m_ui->splitter->setStretchFactor(0, 3);
    m_ui->splitter->setStretchFactor(1, 1);
    m_ui->registerTable->setColumnCount(2);
    m_ui->registerTable->setHorizontalHeaderLabels({tr("Register"), tr("Value")});
    m_ui->registerTable->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_ui->registerTable->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);

    m_checkTimer.setSingleShot(true);
    m_checkTimer.setInterval(kCheckDelayMs);
    connect(&m_checkTimer, &QTimer::timeout, this, &ProgrammingWindow::checkNow);
    connect(m_editor, &QPlainTextEdit::textChanged, this, [this] {
        m_errorLine = 0;
        m_checkTimer.start();
        updateFileLabel();
    });
    connect(m_editor->document(), &QTextDocument::modificationChanged, this,
            [this](bool) { updateFileLabel(); });
    m_registerTimer.setInterval(kRegisterRefreshMs);
    connect(&m_registerTimer, &QTimer::timeout, this, &ProgrammingWindow::refreshRegisters);

    connect(m_ui->openButton, &QPushButton::clicked, this, &ProgrammingWindow::onOpen);
    connect(m_ui->saveButton, &QPushButton::clicked, this, &ProgrammingWindow::onSave);
    connect(m_ui->saveAsButton, &QPushButton::clicked, this, &ProgrammingWindow::onSaveAs);
    connect(m_ui->runButton, &QPushButton::clicked, this, &ProgrammingWindow::onRun);
    connect(m_ui->stepButton, &QPushButton::clicked, this, &ProgrammingWindow::onStep);
    connect(m_ui->pauseButton, &QPushButton::clicked, this, &ProgrammingWindow::onPause);
    connect(m_ui->abortButton, &QPushButton::clicked, this, &ProgrammingWindow::onAbort);
    connect(m_ui->overrideSpin, &QSpinBox::valueChanged, this,
            [this](int percent) { m_driver->setOverride(percent); });
    connect(m_ui->problemList, &QListWidget::itemClicked, this,
            &ProgrammingWindow::onProblemClicked);
    connect(m_ui->problemList, &QListWidget::itemActivated, this,
            &ProgrammingWindow::onProblemClicked);

    connect(m_driver.get(), &link::ProgramDriver::lineChanged, this,
            &ProgrammingWindow::onLineChanged);
    connect(m_driver.get(), &link::ProgramDriver::finished, this, &ProgrammingWindow::onFinished);
    connect(m_driver.get(), &link::ProgramDriver::stateChanged, this,
            [this](core::tp::RunState) { updateButtons(); });
    connect(m_driver.get(), &link::ProgramDriver::programEvent, this,
            [this](const core::tp::RunEvent& e) {
                if (e.type == core::tp::RunEventType::Message) {
                    setStatus(
                        tr("Line %1: %2").arg(e.pos.line).arg(QString::fromStdString(e.message)));
                }
            });
    connect(&m_session.link(), &link::RobotLink::stateChanged, this,
            [this](link::LinkState, const QString&) { updateButtons(); });
    // Run and Step are off while another source moves the robot, saying which.
    connect(&m_session.motion(), &link::MotionControl::motionOwnerChanged, this,
            [this](link::MotionSource owner, const QString& reason) {
                const bool other =
                    owner != link::MotionSource::None && owner != link::MotionSource::Program;
                showMotionOwner(m_ui->statusLabel, other ? reason : QString());
                updateButtons();
            });

    updateFileLabel();
    refreshRegisters();
    updateButtons();
    setStatus(tr("Open a .ls program or type one; problems are listed as you type."));
}

ProgrammingWindow::~ProgrammingWindow() = default;

void ProgrammingWindow::setOpenFileChooser(FileChooser chooser) {
    m_openChooser = std::move(chooser);
}

void ProgrammingWindow::setSaveFileChooser(FileChooser chooser) {
    m_saveChooser = std::move(chooser);
}

QString ProgrammingWindow::statusText() const {
    return m_ui->statusLabel->text();
}

QStringList ProgrammingWindow::problemTexts() const {
    QStringList out;
    for (int i = 0; i < m_ui->problemList->count(); ++i) {
        out << m_ui->problemList->item(i)->text();
    }
    return out;
}

QString ProgrammingWindow::folder() const {
    return m_path.isEmpty() ? QDir::currentPath() : QFileInfo(m_path).absolutePath();
}

bool ProgrammingWindow::fileFailed(const QString& sentence, const QString& path,
                                   const QFileDevice& file) {
    setStatus(sentence.arg(QDir::toNativeSeparators(path), file.errorString()), true);
    return false;
}

bool ProgrammingWindow::loadFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return fileFailed(tr("Cannot open %1: %2"), path, file);
    }
    m_path = QFileInfo(path).absoluteFilePath();
    m_editor->setPlainText(QString::fromUtf8(file.readAll()));
    m_editor->document()->setModified(false);
    checkNow();
    setStatus(tr("Opened %1.").arg(QDir::toNativeSeparators(path)));
    return true;
}

bool ProgrammingWindow::saveToFile(const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return fileFailed(tr("Cannot write %1: %2"), path, file);
    }
    file.write(m_editor->toPlainText().toUtf8());
    if (!file.commit()) {
        return fileFailed(tr("Cannot write %1: %2"), path, file);
    }
    m_path = QFileInfo(path).absoluteFilePath();
    m_editor->document()->setModified(false);
    updateFileLabel();
    setStatus(tr("Saved %1.").arg(QDir::toNativeSeparators(path)));
    return true;
}

void ProgrammingWindow::setUnsavedChangesQuestion(UnsavedChangesQuestion question) {
    m_unsavedQuestion = std::move(question);
}

bool ProgrammingWindow::maybeSave() {
    return resolveUnsavedChanges(m_editor->document()->isModified(), m_unsavedQuestion, this,
                                 [this] { return onSave(); });
}

void ProgrammingWindow::onOpen() {
    openFile(
        this, [this] { return maybeSave(); }, m_openChooser, tr("Open program"), folder(),
        kLsFilter, [this](const QString& path) { loadFile(path); });
}

bool ProgrammingWindow::onSave() {
    return m_path.isEmpty() ? onSaveAs() : saveToFile(m_path);
}

bool ProgrammingWindow::onSaveAs() {
    QString path =
        m_saveChooser(this, tr("Save program"), m_path.isEmpty() ? folder() : m_path, kLsFilter);
    if (path.isEmpty()) {
        setStatus(tr("Not saved."));
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".ls");
    }
    return saveToFile(path);
}

void ProgrammingWindow::checkNow() {
    m_checkTimer.stop();
    const std::string text = m_editor->toPlainText().toStdString();
    const core::tp::ParseResult parsed = core::tp::TpParser::parse(text);
    core::tp::CheckOptions options;
    const core::PointList& points = m_session.points().points();
    options.points = &points;
    const QString dir = folder();
    options.programExists = [dir](const std::string& name) {
        return programFile(dir, name).has_value();
    };
    m_problems = core::tp::TpChecker::check(parsed, options);
    m_ui->problemList->clear();
    // The problems (which stop Run), then the notes on options read and ignored (which do not),
    // with the messages of `deltactl check`.
    const auto addItem = [this](const core::tp::Problem& p, const QString& prefix,
                                const QColor& color) {
        auto* item = new QListWidgetItem(QStringLiteral("%1:%2  %3%4")
                                             .arg(p.pos.line)
                                             .arg(p.pos.column)
                                             .arg(prefix, QString::fromStdString(p.message)),
                                         m_ui->problemList);
        item->setData(Qt::UserRole, static_cast<int>(p.pos.line));
        item->setData(Qt::UserRole + 1, static_cast<int>(p.pos.column));
        item->setForeground(color);
    };
    for (const core::tp::Problem& p : m_problems) {
        addItem(p, {}, kProblemColor);
    }
    for (const core::tp::Problem& n : parsed.notes) {
        addItem(n, tr("note: "), kNoteColor);
    }
    QString title = m_problems.empty() ? tr("<b>Problems</b> — none")
                                       : tr("<b>Problems</b> (%1)").arg(m_problems.size());
    if (!parsed.notes.empty()) {
        title += tr(" · %n note(s)", "", static_cast<int>(parsed.notes.size()));
    }
    m_ui->problemsTitle->setText(title);
    updateSelections();
    updateButtons();
}

void ProgrammingWindow::onProblemClicked() {
    const QListWidgetItem* item = m_ui->problemList->currentItem();
    if (item) {
        m_editor->goTo(item->data(Qt::UserRole).toInt(), item->data(Qt::UserRole + 1).toInt());
    }
}

void ProgrammingWindow::updateSelections() {
    QList<QTextEdit::ExtraSelection> selections;
    auto wholeLine = [this](int line, const QColor& color) {
        QTextEdit::ExtraSelection s;
        s.format.setBackground(color);
        s.format.setProperty(QTextFormat::FullWidthSelection, true);
        s.cursor = QTextCursor(m_editor->document()->findBlockByNumber(line - 1));
        return s;
    };
    if (m_errorLine > 0) {
        selections << wholeLine(m_errorLine, kErrorLineColor);
    } else if (m_runningLine > 0) {
        selections << wholeLine(m_runningLine, kRunningLineColor);
    }
    for (const core::tp::Problem& p : m_problems) {
        const QTextBlock block =
            m_editor->document()->findBlockByNumber(static_cast<int>(p.pos.line) - 1);
        if (!block.isValid()) {
            continue;
        }
        // Underline the word at the problem's column (to the end of the line when it is last).
        const QString text = block.text();
        int start = std::clamp(static_cast<int>(p.pos.column) - 1, 0,
                               std::max(0, static_cast<int>(text.size()) - 1));
        int end = start;
        while (end < text.size() && !text.at(end).isSpace() && text.at(end) != QLatin1Char(';')) {
            ++end;
        }
        if (end == start) {
            end = std::min(static_cast<int>(text.size()), start + 1);
        }
        QTextEdit::ExtraSelection s;
        s.cursor = QTextCursor(block);
        s.cursor.setPosition(block.position() + start);
        s.cursor.setPosition(block.position() + end, QTextCursor::KeepAnchor);
        s.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        s.format.setUnderlineColor(kProblemColor);
        s.format.setToolTip(QString::fromStdString(p.message));
        selections << s;
    }
    m_editor->setExtraSelections(selections);
}

bool ProgrammingWindow::startProgram(bool paused) {
    checkNow();
    if (!m_problems.empty()) {
        setStatus(
            tr("Fix the %n problem(s) first (line %1).", "", static_cast<int>(m_problems.size()))
                .arg(m_problems.front().pos.line),
            true);
        return false;
    }
    if (m_session.link().state() != link::LinkState::Connected) {
        setStatus(tr("Not connected to a robot: connect in the Communication window first."), true);
        return false;
    }
    const core::tp::ParseResult parsed =
        core::tp::TpParser::parse(m_editor->toPlainText().toStdString());
    m_driver->setKinematics(m_session.kinematics());
    m_driver->setOverride(m_ui->overrideSpin->value());
    const QString dir = folder();
    auto loader = [dir](const std::string& name) -> std::optional<core::tp::Program> {
        const auto file = programFile(dir, name);
        QFile f(file ? QString::fromStdString(file->string()) : QString());
        if (!file || !f.open(QIODevice::ReadOnly)) {
            return std::nullopt;
        }
        core::tp::ParseResult r = core::tp::TpParser::parse(f.readAll().toStdString());
        return r.ok() ? std::optional<core::tp::Program>(std::move(r.program)) : std::nullopt;
    };
    m_errorLine = 0;
    const core::tp::RunResult r =
        m_driver->start(parsed.program, m_session.points().points(), loader, paused);
    if (r != core::tp::RunResult::Ok) {
        const QString why = r == core::tp::RunResult::LinkDown ? tr("link down")
                            : r == core::tp::RunResult::Busy
                                ? m_session.motion().refusal(link::MotionSource::Program).toLower()
                                : tr("busy");
        setStatus(tr("The program could not start (%1).").arg(why), true);
        return false;
    }
    m_editor->setReadOnly(true);
    m_registerTimer.start();
    setStatus(paused ? tr("Paused at line %1: Step executes it.").arg(m_driver->currentLine())
                     : tr("Running…"));
    updateButtons();
    return true;
}

void ProgrammingWindow::onRun() {
    if (m_driver->runner().state() == core::tp::RunState::Paused) {
        if (m_driver->resume() == core::tp::RunResult::Ok) {
            setStatus(tr("Running…"));
        }
        return;
    }
    startProgram(false);
}

void ProgrammingWindow::onStep() {
    if (!m_driver->runner().active()) {
        startProgram(true);
        return;
    }
    if (m_driver->step() == core::tp::RunResult::Ok) {
        setStatus(tr("Stepping line %1…").arg(m_driver->currentLine()));
    }
}

void ProgrammingWindow::onPause() {
    if (m_driver->pause() == core::tp::RunResult::Ok) {
        setStatus(
            tr("Paused at line %1 (a move in progress finishes).").arg(m_driver->currentLine()));
    }
}

void ProgrammingWindow::onAbort() {
    m_driver->abort();
}

void ProgrammingWindow::onLineChanged(int line) {
    m_runningLine = line;
    m_editor->setMarkedLine(line);
    if (line > 0) {
        const QTextBlock block = m_editor->document()->findBlockByNumber(line - 1);
        if (block.isValid()) {
            QTextCursor c(block);
            m_editor->setTextCursor(c);
            m_editor->ensureCursorVisible();
        }
    }
    updateSelections();
    if (m_driver->runner().state() == core::tp::RunState::Paused) {
        setStatus(tr("Paused at line %1.").arg(line));
    }
}

void ProgrammingWindow::onFinished(bool ok, const QString& message) {
    m_registerTimer.stop();
    refreshRegisters();
    m_editor->setReadOnly(false);
    m_runningLine = 0;
    m_editor->setMarkedLine(0);
    if (!ok && m_driver->endReason() != link::ProgramDriver::EndReason::Aborted) {
        m_errorLine = static_cast<int>(m_driver->runner().error().pos.line);
        if (m_errorLine == 0) {
            m_errorLine = m_driver->currentLine();
        }
        m_editor->goTo(m_errorLine, 1);
    }
    updateSelections();
    setStatus(ok ? tr("END reached: %n statement(s) executed.", "",
                      static_cast<int>(m_driver->runner().statementsExecuted()))
                 : tr("Stopped: %1").arg(message),
              !ok);
    updateButtons();
}

void ProgrammingWindow::refreshRegisters() {
    const core::tp::ProgramRunner& runner = m_driver->runner();
    QTableWidget* table = m_ui->registerTable;
    const auto& registers = runner.registers();
    const auto& positions = runner.positionRegisters();
    table->setRowCount(static_cast<int>(registers.size() + positions.size()));
    int row = 0;
    auto put = [&](const QString& name, const QString& value) {
        for (int column = 0; column < 2; ++column) {
            QTableWidgetItem* item = table->item(row, column);
            if (!item) {
                item = new QTableWidgetItem;
                table->setItem(row, column, item);
            }
            item->setText(column == 0 ? name : value);
        }
        ++row;
    };
    for (const auto& [index, value] : registers) {
        put(QStringLiteral("R[%1]").arg(index),
            QString::fromStdString(core::tp::TpPrinter::number(value)));
    }
    for (const auto& [index, pr] : positions) {
        put(QStringLiteral("PR[%1]").arg(index), positionRegisterText(pr));
    }
}

void ProgrammingWindow::updateButtons() {
    const core::tp::RunState state = m_driver->runner().state();
    const bool active = m_driver->runner().active();
    const bool connected = m_session.link().state() == link::LinkState::Connected;
    // Another source moving the robot keeps a program from starting (not from resuming: a
    // paused program still owns the robot).
    const QString busy = m_session.motion().refusal(link::MotionSource::Program);
    const bool free = busy.isEmpty();
    m_ui->runButton->setEnabled(connected && free &&
                                (!active || state == core::tp::RunState::Paused));
    showBusyReason(m_ui->runButton, busy);
    showBusyReason(m_ui->stepButton, busy);
    m_ui->runButton->setText(state == core::tp::RunState::Paused ? tr("Resume") : tr("Run"));
    m_ui->stepButton->setEnabled(connected && free &&
                                 (!active || state == core::tp::RunState::Paused));
    m_ui->pauseButton->setEnabled(state == core::tp::RunState::Running);
    m_ui->abortButton->setEnabled(active);
    m_ui->openButton->setEnabled(!active);
}

void ProgrammingWindow::updateFileLabel() {
    const QString name = m_path.isEmpty() ? tr("untitled.ls") : QFileInfo(m_path).fileName();
    m_ui->fileLabel->setText(m_editor->document()->isModified() ? tr("%1 (modified)").arg(name)
                                                                : name);
}

void ProgrammingWindow::setStatus(const QString& text, bool error) {
    showStatus(m_ui->statusLabel, text, error);
}

} // namespace deltalab::app
