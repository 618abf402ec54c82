#include <algorithm>

#include <QDir>
#include <QFileDialog>
#include <QHeaderView>
#include <QLayout>
#include <QSaveFile>
#include <QScrollBar>
#include <QStandardPaths>

#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/app/traffic_log_filter.h>
#include <deltalab/app/traffic_log_model.h>
#include <deltalab/app/traffic_log_window.h>

#include "ui_traffic_log_window.h"

namespace deltalab::app {

namespace {

const QString kCsvFilter = QStringLiteral("CSV files (*.csv);;All files (*)");

/// The function codes the map uses, for the filter.
constexpr int kFunctionCodes[] = {1, 2, 3, 4, 5, 6, 15, 16};

/// Initial column widths [px]; fixed, so that no row is ever measured.
constexpr int kColumnWidths[] = {72, 180, 60, 48, 0 /* values: stretches */, 215, 120};

/// One CSV field, quoted when it needs to be (RFC 4180).
QString csvField(const QString& s) {
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) &&
        !s.contains(QLatin1Char('\n'))) {
        return s;
    }
    QString quoted = s;
    quoted.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

} // namespace

TrafficLogWindow::TrafficLogWindow(RobotSession& session, QWidget* parent)
    : QWidget(parent)
    , m_session(session)
    , m_ui(std::make_unique<::Ui::TrafficLogWindow>())
    , m_model(new TrafficLogModel(this))
    , m_filter(new TrafficLogFilter(this))
    , m_pending(m_model->capacity()) {
    m_ui->setupUi(this);
    m_filter->setSourceModel(m_model);
    m_ui->table->setModel(m_filter);

    QHeaderView* header = m_ui->table->horizontalHeader();
    for (int c = 0; c < TrafficLogModel::ColumnCount; ++c) {
        if (c == TrafficLogModel::Values) {
            header->setSectionResizeMode(c, QHeaderView::Stretch);
        } else {
            header->setSectionResizeMode(c, QHeaderView::Interactive);
            m_ui->table->setColumnWidth(c, kColumnWidths[c]);
        }
    }
    QHeaderView* rows = m_ui->table->verticalHeader();
    rows->setSectionResizeMode(QHeaderView::Fixed);
    rows->setDefaultSectionSize(fontMetrics().height() + 6);
    rows->hide();

    m_ui->functionCombo->addItem(tr("All"), 0);
    for (int code : kFunctionCodes) {
        m_ui->functionCombo->addItem(QStringLiteral("%1 %2")
                                         .arg(code, 2, 10, QLatin1Char('0'))
                                         .arg(TrafficLogModel::functionName(code)),
                                     code);
    }
    connect(m_ui->functionCombo, &QComboBox::currentIndexChanged, this, [this](int index) {
        m_filter->setFunctionCode(m_ui->functionCombo->itemData(index).toInt());
        updateStatus();
    });
    connect(m_ui->errorsOnlyCheck, &QCheckBox::toggled, this, [this](bool on) {
        m_filter->setErrorsOnly(on);
        updateStatus();
    });
    connect(m_ui->textFilterEdit, &QLineEdit::textChanged, this, [this](const QString& text) {
        m_filter->setText(text);
        updateStatus();
    });
    connect(m_ui->pauseButton, &QPushButton::toggled, this, &TrafficLogWindow::setPaused);
    connect(m_ui->clearButton, &QPushButton::clicked, this, &TrafficLogWindow::clear);
    connect(m_ui->saveButton, &QPushButton::clicked, this, &TrafficLogWindow::saveAs);

    m_saveChooser = saveFileDialog();

    connect(&m_session.link(), &link::RobotLink::trafficLogged, this,
            &TrafficLogWindow::onTrafficLogged);
    m_flushTimer.setInterval(kFlushIntervalMs);
    connect(&m_flushTimer, &QTimer::timeout, this, &TrafficLogWindow::flush);
    // The timer runs only while the window is shown (showEvent, hideEvent).
    updateStatus();
}

TrafficLogWindow::~TrafficLogWindow() = default;

QSize TrafficLogWindow::sizeHint() const {
    int columns = kValuesWidthPx;
    for (int c = 0; c < TrafficLogModel::ColumnCount; ++c) {
        columns += c == TrafficLogModel::Values ? 0 : kColumnWidths[c];
    }
    const QTableView* table = m_ui->table;
    const QMargins margins = layout() ? layout()->contentsMargins() : QMargins();
    const int width = columns + 2 * table->frameWidth() +
                      table->verticalScrollBar()->sizeHint().width() + margins.left() +
                      margins.right();
    return {std::max(width, QWidget::sizeHint().width()), QWidget::sizeHint().height()};
}

void TrafficLogWindow::setSaveFileChooser(FileChooser chooser) {
    m_saveChooser = std::move(chooser);
}

int TrafficLogWindow::pendingLimit() const {
    return m_model->capacity();
}

void TrafficLogWindow::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    flush(); // what came while hidden
    m_flushTimer.start();
}

void TrafficLogWindow::hideEvent(QHideEvent* event) {
    m_flushTimer.stop();
    QWidget::hideEvent(event);
}

void TrafficLogWindow::onTrafficLogged(const link::TrafficEntry& entry) {
    // Hidden or paused for long: the ring keeps the newest entries only (the table would drop
    // the rest anyway), in memory it took at construction.
    if (m_pending.capacity() != pendingLimit()) {
        m_pending.setCapacity(pendingLimit()); // the model's capacity changed
    }
    m_pending.push(entry);
}

void TrafficLogWindow::flush() {
    if (m_paused) {
        updateStatus(); // the count of entries waiting
        return;
    }
    if (m_pending.isEmpty()) {
        return;
    }
    QScrollBar* bar = m_ui->table->verticalScrollBar();
    // Follow the newest row unless the user scrolled up to read something.
    const bool atBottom = bar->value() >= bar->maximum() - 2;
    // The entries were sent with the link's current word order: the link decodes with it too.
    m_model->countDropped(m_pending.droppedCount());
    m_model->append(m_pending.takeAll(), m_session.link().settings().wordOrder);
    if (atBottom) {
        m_ui->table->scrollToBottom();
    }
    updateStatus();
}

void TrafficLogWindow::setPaused(bool paused) {
    if (paused == m_paused) {
        return;
    }
    m_paused = paused;
    {
        const QSignalBlocker block(m_ui->pauseButton);
        m_ui->pauseButton->setChecked(paused);
    }
    m_ui->pauseButton->setText(paused ? tr("Resume") : tr("Pause"));
    if (!paused) {
        flush();
    }
    updateStatus();
}

void TrafficLogWindow::clear() {
    m_pending.clear();
    m_model->clear();
    m_message.clear();
    updateStatus();
}

bool TrafficLogWindow::saveAs() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                        QDir::separator() + QStringLiteral("traffic-log.csv");
    const QString path = m_saveChooser(this, tr("Save traffic log"), dir, kCsvFilter);
    if (path.isEmpty()) {
        return false;
    }
    return saveToFile(path);
}

bool TrafficLogWindow::saveToFile(const QString& path) {
    flush();
    // QSaveFile writes a temporary file next to `path` and renames it on commit: a failed
    // save leaves any old file as it was.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        setStatus(
            tr("Could not save %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
            true);
        return false;
    }
    QString out = QStringLiteral(
        "time_s,function,name,address,count,values,raw,ok,exception,error,round_trip_ms\n");
    const int rows = m_filter->rowCount();
    for (int r = 0; r < rows; ++r) {
        const int source = m_filter->mapToSource(m_filter->index(r, 0)).row();
        const link::TrafficEntry e = m_model->entry(source);
        const auto cell = [&](int column) {
            return m_model->data(m_model->index(source, column)).toString();
        };
        const QStringList fields{
            cell(TrafficLogModel::Time),
            QString::number(e.functionCode),
            TrafficLogModel::functionName(e.functionCode),
            QString::number(e.address),
            QString::number(e.count),
            cell(TrafficLogModel::Values),
            TrafficLogModel::rawText(e),
            e.ok ? QStringLiteral("1") : QStringLiteral("0"),
            QString::number(e.exceptionCode),
            e.ok ? QString() : TrafficLogModel::resultText(e),
            cell(TrafficLogModel::RoundTrip),
        };
        QStringList quoted;
        quoted.reserve(fields.size());
        for (const QString& f : fields) {
            quoted << csvField(f);
        }
        out += quoted.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    const QByteArray bytes = out.toUtf8();
    if (file.write(bytes) != bytes.size() || !file.commit()) {
        setStatus(
            tr("Could not save %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()),
            true);
        return false;
    }
    setStatus(tr("Saved %n row(s) to %1.", nullptr, rows).arg(QDir::toNativeSeparators(path)));
    return true;
}

QString TrafficLogWindow::statusText() const {
    return m_ui->statusLabel->text();
}

void TrafficLogWindow::setStatus(const QString& text, bool error) {
    m_message = text;
    m_messageIsError = error;
    updateStatus();
}

void TrafficLogWindow::updateStatus() {
    QString text = tr("%1 of %2 entries shown").arg(m_filter->rowCount()).arg(m_model->rowCount());
    if (m_model->droppedCount() > 0) {
        text += tr("; %1 older ones dropped (buffer of %2)")
                    .arg(m_model->droppedCount())
                    .arg(m_model->capacity());
    }
    if (m_paused) {
        text += tr("; paused, %1 new waiting").arg(m_pending.size());
    }
    if (!m_message.isEmpty()) {
        text += QStringLiteral(". ") + m_message;
    }
    m_ui->statusLabel->setText(text);
    // setStyleSheet re-polishes even when nothing changed: only on a change (flushes are 10/s).
    const QString style =
        m_messageIsError && !m_message.isEmpty() ? toneStyle(Tone::Error) : QString();
    if (m_ui->statusLabel->styleSheet() != style) {
        m_ui->statusLabel->setStyleSheet(style);
    }
}

} // namespace deltalab::app
