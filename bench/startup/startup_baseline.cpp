/// deltalab_startup_baseline: a minimal Qt Widgets main window — QMainWindow, an MDI area, a
/// menu bar and a status bar, at deltalab's first-start size — that prints "baseline ready" on
/// stdout once it has painted, with the same test as `deltalab --print-ready` (minus the robot
/// link). scripts/bench_startup.sh times both from the process start to that line and reads
/// their resident memory, in the same run (docs/benchmarks.md, "GUI start-up and memory").

#include <cstdio>

#include <QApplication>
#include <QEvent>
#include <QMainWindow>
#include <QMdiArea>
#include <QMenuBar>
#include <QMetaObject>
#include <QStatusBar>

namespace {

/// Prints the ready line after the first repaint of `window` (any of its widgets painting).
class ReadyReporter : public QObject {
public:
    explicit ReadyReporter(QWidget& window)
        : QObject(&window)
        , m_window(window) {
        qApp->installEventFilter(this);
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint && watched->isWidgetType() &&
            static_cast<QWidget*>(watched)->window() == &m_window) {
            qApp->removeEventFilter(this);
            QMetaObject::invokeMethod(
                this,
                [] {
                    std::printf("baseline ready\n");
                    std::fflush(stdout);
                },
                Qt::QueuedConnection);
        }
        return false;
    }

private:
    QWidget& m_window;
};

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QMainWindow window;
    window.setWindowTitle(QStringLiteral("baseline"));
    window.setCentralWidget(new QMdiArea(&window));
    for (const char* title : {"&File", "&Robot", "&Window", "&Help"}) {
        window.menuBar()
            ->addMenu(QString::fromLatin1(title))
            ->addAction(QStringLiteral("Quit"), &app, &QApplication::quit);
    }
    window.statusBar()->showMessage(QStringLiteral("Disconnected"));
    window.resize(1280, 800);
    new ReadyReporter(window); // owned by the window
    window.show();
    return app.exec();
}
