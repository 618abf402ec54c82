#include <algorithm>
#include <cmath>

#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QLabel>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTime>
#include <QToolBar>
#include <QUrl>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/main_window.h>
#include <deltalab/app/position_window.h>
#include <deltalab/app/robot_session.h>
#include <deltalab/app/status_line.h>
#include <deltalab/app/user_guide_window.h>
#include <deltalab/app/window_registry.h>
#include <deltalab/version.h>

#include "ui_main_window.h"

namespace deltalab::app {

namespace {

/// The main window's size on the first start [px].
constexpr int kFirstStartWidth = 1280;
constexpr int kFirstStartHeight = 800;
/// Room left for a window manager's title bar and borders before the window is shown [px].
const QSize kFrameAllowance(16, 48);

} // namespace

MainWindow::MainWindow(RobotSession& session, QWidget* parent, const DataLocations& locations)
    : QMainWindow(parent)
    , m_session(session)
    , m_ui(std::make_unique<::Ui::MainWindow>())
    , m_data(locations) {
    m_ui->setupUi(this);
    setCentralWidget(m_ui->mdiArea);

    // The Window menu follows the registry's order, a separator after each of its groups.
    const std::vector<WindowKind>& kinds = windowRegistry();
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        addPane(kinds[i], QString::fromLatin1(windowShortcut(i)));
        if (i + 1 == kinds.size() || kinds[i + 1].group != kinds[i].group) {
            m_ui->menuWindow->insertSeparator(m_ui->actionTile);
        }
    }

    connect(m_ui->actionQuit, &QAction::triggered, this, &QWidget::close);
    connect(m_ui->actionTile, &QAction::triggered, this, &MainWindow::tileWindows);
    connect(m_ui->actionCascade, &QAction::triggered, m_ui->mdiArea, &QMdiArea::cascadeSubWindows);
    connect(m_ui->actionResetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(m_ui->actionUserGuide, &QAction::triggered, this, &MainWindow::showUserGuide);
    connect(m_ui->actionExamples, &QAction::triggered, this, &MainWindow::showExamples);
    connect(m_ui->actionAbout, &QAction::triggered, this, &MainWindow::showAbout);

    setupHold();
    setupStatusBar();
    restoreLayout();
}

void MainWindow::setupHold() {
    // One action for the whole pendant: its Esc works in every subwindow (they are all in this
    // window), and a dialog of its own keeps its Esc.
    m_holdAction = new QAction(tr("HOLD"), this);
    m_holdAction->setObjectName(QStringLiteral("actionHold"));
    m_holdAction->setShortcut(QKeySequence(Qt::Key_Escape));
    m_holdAction->setShortcutContext(Qt::WindowShortcut);
    m_holdAction->setToolTip(tr("HOLD (Esc): stop the robot where it is, and the replay or "
                                "program that moves it"));
    connect(m_holdAction, &QAction::triggered, this, [this] { m_session.hold(); });
    QToolBar* bar = addToolBar(tr("Robot"));
    bar->setObjectName(QStringLiteral("robotToolBar"));
    bar->setMovable(false);
    bar->addAction(m_holdAction);
    if (QWidget* button = bar->widgetForAction(m_holdAction)) {
        button->setObjectName(QStringLiteral("holdButton"));
        button->setStyleSheet(QStringLiteral("QToolButton { color: white; background: #b00020; "
                                             "font-weight: bold; padding: 2px 14px; }"));
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::addPane(const WindowKind& kind, const QString& shortcut) {
    QWidget* content = kind.create(m_session);
    QMdiSubWindow* window = m_ui->mdiArea->addSubWindow(content);
    window->setObjectName(QLatin1String(kind.key) + QStringLiteral("Frame"));
    window->setWindowTitle(content->windowTitle());
    // Closing hides (the original's behaviour); the Window menu brings it back.
    window->setAttribute(Qt::WA_DeleteOnClose, false);
    window->installEventFilter(this);

    QAction* toggle = new QAction(content->windowTitle(), this);
    toggle->setCheckable(true);
    toggle->setChecked(true);
    toggle->setShortcut(QKeySequence(shortcut));
    connect(toggle, &QAction::toggled, this, [window, this](bool on) {
        window->setVisible(on);
        if (on) {
            // Whole, and on screen: a window the arrangement left out, or that was left
            // outside the area or smaller than its controls, opens at its own size.
            const QRect inside(QPoint(0, 0), m_ui->mdiArea->viewport()->size());
            if (!inside.contains(window->geometry()) ||
                window->width() < window->minimumSizeHint().width() ||
                window->height() < window->minimumSizeHint().height()) {
                window->setGeometry(ownPlace(window->widget()));
            }
            window->raise();
            m_ui->mdiArea->setActiveSubWindow(window);
        }
    });
    m_ui->menuWindow->insertAction(m_ui->actionTile, toggle);
    m_panes.push_back({&kind, content, window, toggle});
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Show || event->type() == QEvent::Hide) {
        for (const Pane& p : m_panes) {
            if (p.window == watched) {
                const QSignalBlocker block(p.toggle);
                p.toggle->setChecked(event->type() == QEvent::Show);
            }
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

QMdiSubWindow* MainWindow::subWindowOf(const QWidget* content) const {
    for (const Pane& p : m_panes) {
        if (p.content == content) {
            return p.window;
        }
    }
    return nullptr;
}

QSize MainWindow::neededSize(const QWidget* content) const {
    const QMdiSubWindow* window = subWindowOf(content);
    // The frame: title bar and borders around the content.
    const QSize frame = window && window->widget()
                            ? window->minimumSizeHint() - window->widget()->minimumSizeHint()
                            : QSize(0, 0);
    QSize need = content->minimumSizeHint().expandedTo(content->sizeHint());
    // A scroll area's contents count whole: a window that fits them shows no scroll bar.
    for (const QScrollArea* area : content->findChildren<QScrollArea*>()) {
        if (area->widget()) {
            const QSize inner =
                area->widget()->minimumSizeHint().expandedTo(area->widget()->sizeHint());
            // What lies around the scroll area in the window (none in Communication).
            const QSize around =
                (content->minimumSizeHint() - area->minimumSizeHint()).expandedTo(QSize(0, 0));
            need = need.expandedTo(inner + around + QSize(2, 2));
        }
    }
    for (const Pane& p : m_panes) {
        if (p.content == content && p.kind->neededHeight) {
            need.setHeight(p.kind->neededHeight(*content, need.height()));
        }
    }
    return need + frame.expandedTo(QSize(0, 0));
}

void MainWindow::noWindowOf(const char* type) {
    qFatal("MainWindow::window: no subwindow of type %s in the window registry", type);
}

QWidget* MainWindow::placed(DefaultPlace place) const {
    for (const Pane& p : m_panes) {
        if (p.kind->place == place) {
            return p.content;
        }
    }
    Q_ASSERT_X(false, "MainWindow::placed", "no window of the registry holds this place");
    return nullptr;
}

void MainWindow::resetLayout() {
    const QSize area = m_ui->mdiArea->viewport()->size();
    const int w = std::max(area.width(), 640);
    const int h = std::max(area.height(), 400);
    // The places of the registry (DefaultPlace), here with the windows that hold them.
    QWidget* const control = placed(DefaultPlace::LeftTop);
    QWidget* const communication = placed(DefaultPlace::LeftBelow);
    QWidget* const position = placed(DefaultPlace::RightTop);
    QWidget* const robotView = placed(DefaultPlace::RightBelow);
    QWidget* const dimensions = placed(DefaultPlace::BesideView);
    // Left: Control above Communication; right: Position (at least the rows of points its
    // entry asks for) above the Robot view, and Dimensions beside the view when both fit
    // whole. Each window gets the height its controls need where the screen allows it (a short
    // screen puts Communication beside the view); the Hidden ones, and Dimensions on a small
    // screen, start hidden and open at their own size (ownPlace).
    const QSize controlNeed = neededSize(control);
    const int left = std::max(w * 2 / 5, std::min(controlNeed.width(), w / 2));
    const int right = w - left;
    const QSize communicationNeed = neededSize(communication);
    const int positionHeight =
        std::clamp(std::max(neededSize(position).height(), h * 2 / 5), 0, h * 3 / 5);
    const int below = h - positionHeight;
    // Communication below Control when the column holds both whole, else beside the view.
    const bool communicationLeft = controlNeed.height() + communicationNeed.height() <= h;
    const int controlHeight = communicationLeft ? controlNeed.height() : h;
    const int communicationWidth =
        communicationLeft ? 0 : std::min(communicationNeed.width(), right / 2);
    const QSize dims = neededSize(dimensions);
    const int besideView = right - communicationWidth;
    const bool withDimensions =
        below >= dims.height() &&
        besideView - dims.width() >= neededSize(robotView).width() / 2 + 180;
    const int viewWidth = besideView - (withDimensions ? dims.width() : 0);
    struct Placed {
        QWidget* content;
        QRect rect;
    };
    std::vector<Placed> layout = {
        {control, QRect(0, 0, left, controlHeight)},
        {position, QRect(left, 0, right, positionHeight)},
        {robotView, QRect(left, positionHeight, viewWidth, below)},
    };
    if (communicationLeft) {
        layout.push_back({communication, QRect(0, controlHeight, left, h - controlHeight)});
    } else {
        layout.push_back(
            {communication, QRect(left + besideView, positionHeight, communicationWidth, below)});
    }
    if (withDimensions) {
        layout.push_back(
            {dimensions, QRect(left + viewWidth, positionHeight, dims.width(), below)});
    }
    m_defaultRects.clear();
    for (const Pane& p : m_panes) {
        const auto placed = std::find_if(layout.begin(), layout.end(), [&](const Placed& item) {
            return item.content == p.content;
        });
        if (placed == layout.end()) {
            p.window->hide();
            p.window->setGeometry(ownPlace(p.content));
            continue;
        }
        p.window->showNormal();
        p.window->setGeometry(placed->rect);
        p.window->show();
        m_defaultRects.emplace_back(p.window, p.window->geometry());
    }
}

void MainWindow::tileWindows() {
    // Not QMdiArea::tileSubWindows: that one resizes the main window until every tile holds
    // its subwindow's minimum size, past the screen's edge with ten windows.
    std::vector<QMdiSubWindow*> shown;
    for (const Pane& p : m_panes) {
        if (p.window->isVisible()) {
            shown.push_back(p.window);
        }
    }
    if (shown.empty()) {
        return;
    }
    const QSize area = m_ui->mdiArea->viewport()->size();
    const int n = static_cast<int>(shown.size());
    const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const int rows = (n + columns - 1) / columns;
    for (int i = 0; i < n; ++i) {
        const int row = i / columns;
        // The last row's windows share its whole width.
        const int inRow = row == rows - 1 ? n - row * columns : columns;
        const int col = i % columns;
        const int x0 = area.width() * col / inRow;
        const int x1 = area.width() * (col + 1) / inRow;
        const int y0 = area.height() * row / rows;
        const int y1 = area.height() * (row + 1) / rows;
        shown[static_cast<std::size_t>(i)]->showNormal();
        shown[static_cast<std::size_t>(i)]->setGeometry(QRect(x0, y0, x1 - x0, y1 - y0));
    }
    m_defaultRects.clear(); // an arrangement of the student's
}

QRect MainWindow::ownPlace(const QWidget* content) const {
    const QSize area = m_ui->mdiArea->viewport()->size();
    const QSize size = neededSize(content).boundedTo(area);
    // Over the right-hand side, where the view and Position are: Control stays usable.
    return QRect(QPoint(std::max(0, area.width() - size.width()), 0), size);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    // The MDI area takes its new size in the same layout pass: re-flow once it has.
    if (!m_defaultRects.empty() && !m_reflowQueued) {
        m_reflowQueued = true;
        QMetaObject::invokeMethod(this, &MainWindow::reflowIfDefault, Qt::QueuedConnection);
    }
}

void MainWindow::showMaximizedAlone(const QWidget* content) {
    if (QMdiSubWindow* w = subWindowOf(content)) {
        m_defaultRects.clear();
        w->showMaximized();
    }
}

void MainWindow::reflowIfDefault() {
    m_reflowQueued = false;
    const bool untouched =
        !m_defaultRects.empty() &&
        std::all_of(m_defaultRects.begin(), m_defaultRects.end(), [](const auto& placed) {
            return placed.first->isVisible() && placed.first->geometry() == placed.second;
        });
    if (untouched) {
        resetLayout();
    } else {
        m_defaultRects.clear(); // arranged by hand: keep it
    }
}

void MainWindow::restoreLayout() {
    QSettings s;
    const QByteArray geometry = s.value(settings::kMainGeometry).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        // The first start: 1280x800, or less so that the window and its frame fit the screen
        // (the status bar stays on screen on a laptop).
        QSize size(kFirstStartWidth, kFirstStartHeight);
        if (const QScreen* screenNow = screen()) {
            size = size.boundedTo(screenNow->availableGeometry().size() - kFrameAllowance);
        }
        resize(size);
    }
    restoreState(s.value(settings::kMainState).toByteArray());
    bool any = false;
    for (const Pane& p : m_panes) {
        const QString key = settings::kWindowsGroup + '/' + QLatin1String(p.kind->key);
        const QRect rect = s.value(key + QStringLiteral("/rect")).toRect();
        if (rect.isValid()) {
            any = true;
            p.window->setGeometry(rect);
            p.window->setVisible(s.value(key + QStringLiteral("/visible"), true).toBool());
        }
    }
    if (!any) {
        // First start: the layout is applied once the MDI area has its real size.
        QMetaObject::invokeMethod(this, &MainWindow::resetLayout, Qt::QueuedConnection);
    }
}

void MainWindow::saveLayout() const {
    QSettings s;
    s.setValue(settings::kMainGeometry, saveGeometry());
    s.setValue(settings::kMainState, saveState());
    for (const Pane& p : m_panes) {
        const QString key = settings::kWindowsGroup + '/' + QLatin1String(p.kind->key);
        s.setValue(key + QStringLiteral("/rect"), p.window->geometry());
        s.setValue(key + QStringLiteral("/visible"), p.window->isVisible());
    }
}

void MainWindow::setupStatusBar() {
    m_linkLabel = new QLabel(tr("Disconnected"), this);
    m_reachedLamp = new QLabel(QStringLiteral("○ reached"), this);
    m_effectorLabel = new QLabel(tr("Effector off"), this);
    m_errorLabel = new QLabel(this);
    m_errorLabel->setStyleSheet(toneStyle(Tone::Error));
    statusBar()->addWidget(m_linkLabel);
    statusBar()->addWidget(m_reachedLamp);
    statusBar()->addWidget(m_effectorLabel);
    statusBar()->addWidget(m_errorLabel, 1);

    const link::RobotLink& robot = m_session.link();
    connect(&robot, &link::RobotLink::stateChanged, this,
            [this](link::LinkState state, const QString& reason) {
                QString text = tr("Link: %1").arg(QString::fromLatin1(link::toString(state)));
                if (state == link::LinkState::Connected) {
                    text += QStringLiteral(" (%1:%2)")
                                .arg(m_session.link().settings().host)
                                .arg(m_session.link().settings().port);
                    if (m_session.usingEmbedded()) {
                        text += tr(", embedded robot");
                    }
                }
                m_linkLabel->setText(text);
                if (state == link::LinkState::Reconnecting || state == link::LinkState::Error) {
                    m_errorLabel->setText(reason);
                }
            });
    connect(&robot, &link::RobotLink::feedbackReceived, this, [this](const link::RobotFeedback& f) {
        const bool reached =
            f.hasActuals ? (f.status & core::regs::kStatusReached) != 0 : f.reached;
        if (f.held()) {
            m_reachedLamp->setText(tr("■ held"));
            m_reachedLamp->setStyleSheet(toneStyle(Tone::Pending));
        } else {
            m_reachedLamp->setText(reached ? QStringLiteral("● reached")
                                           : QStringLiteral("○ moving"));
            m_reachedLamp->setStyleSheet(toneStyle(reached ? Tone::Good : Tone::Pending));
        }
        m_effectorLabel->setText(f.effectorOn ? tr("Effector ON") : tr("Effector off"));
    });
    auto showError = [this](const QString& message) {
        m_errorLabel->setText(QStringLiteral("%1  %2").arg(
            QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), message));
    };
    connect(&m_session, &RobotSession::targetRejected, this, showError);
    connect(&m_session, &RobotSession::errorOccurred, this, showError);
    connect(&robot, &link::RobotLink::targetRefused, this,
            [showError](quint16, int code, const QString& reason) {
                showError(
                    tr("The robot refused the target: exception %1 (%2)").arg(code).arg(reason));
            });
    connect(&m_session, &RobotSession::targetSent, this, [this] { m_errorLabel->clear(); });
    connect(&m_session, &RobotSession::holdSent, this,
            [this, showError](bool ok, const QString& how) {
                if (ok) {
                    m_errorLabel->setStyleSheet(toneStyle(Tone::Pending));
                    m_errorLabel->setText(how);
                } else {
                    m_errorLabel->setStyleSheet(toneStyle(Tone::Error));
                    showError(how);
                }
            });
}

void MainWindow::reopenLastPointFile() {
    PositionWindow* position = window<PositionWindow>();
    const QString before = position->statusText();
    const bool loaded = position->reopenLastFile();
    if (position->statusText() != before) {           // there was a last file
        const QString earlier = m_errorLabel->text(); // the robot connected to, say
        showNote(earlier.isEmpty() ? position->statusText()
                                   : earlier + QStringLiteral("; ") + position->statusText());
        if (!loaded) {
            m_errorLabel->setStyleSheet(toneStyle(Tone::Error));
        }
    }
}

void MainWindow::showNote(const QString& text) {
    m_errorLabel->setStyleSheet(toneStyle(Tone::Normal));
    m_errorLabel->setText(text);
}

QString MainWindow::statusText() const {
    return QStringList{m_linkLabel->text(), m_reachedLamp->text(), m_effectorLabel->text(),
                       m_errorLabel->text()}
        .join(QStringLiteral(" | "));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    for (const Pane& p : m_panes) {
        if (p.kind->maybeSave && !p.kind->maybeSave(*p.content)) {
            event->ignore();
            return;
        }
    }
    saveLayout();
    event->accept();
}

void MainWindow::showUserGuide() {
    if (m_data.userGuide().isEmpty()) {
        showMessage(tr("User guide"),
                    tr("The user guide is not installed. DeltaLab looked for it here:\n%1")
                        .arg(m_data.searched().join(QLatin1Char('\n'))));
        return;
    }
    if (!m_userGuide) {
        m_userGuide = new UserGuideWindow(m_data.userGuide(), this);
        m_userGuide->setAttribute(Qt::WA_DeleteOnClose);
    }
    m_userGuide->show();
    m_userGuide->raise();
    m_userGuide->activateWindow();
}

void MainWindow::showExamples() {
    const QString dir = m_data.examplesDir();
    if (dir.isEmpty()) {
        showMessage(tr("Examples"),
                    tr("The example programs are not installed. DeltaLab looked for them "
                       "here:\n%1")
                        .arg(m_data.searched().join(QLatin1Char('\n'))));
        return;
    }
    if (!QDesktopServices::openUrl(QUrl::fromLocalFile(dir))) {
        showMessage(tr("Examples"),
                    tr("No file manager could open the examples folder. The example programs "
                       "and point lists are in:\n%1\nOpen them from the Programming and "
                       "Position windows.")
                        .arg(QDir::toNativeSeparators(dir)));
    }
}

void MainWindow::showAbout() {
    auto* box = new QMessageBox(this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("aboutBox"));
    box->setWindowTitle(tr("About DeltaLab"));
    box->setIconPixmap(windowIcon().pixmap(64, 64));
    box->setTextFormat(Qt::RichText);
    box->setText(
        tr("<b>DeltaLab %1</b> — a teaching pendant for a delta robot.<br>Jog in Joint and "
           "World mode, teach and replay points, write TP-style programs, and drive any robot "
           "that speaks the DeltaLab Modbus TCP register map; the virtual robot is built in."
           "<br><br>Built with Qt %2, running on Qt %3.")
            .arg(QString::fromLatin1(kVersion), QStringLiteral(QT_VERSION_STR),
                 QString::fromLatin1(qVersion())));
    box->open();
}

void MainWindow::showMessage(const QString& title, const QString& text) {
    auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

} // namespace deltalab::app
