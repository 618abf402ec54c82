#include <QAction>
#include <QFileInfo>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QToolBar>
#include <QVBoxLayout>

#include <deltalab/app/user_guide_window.h>

namespace deltalab::app {

namespace {

/// The widest a picture is drawn [px]: the docs' screenshots are up to 1600 px wide.
constexpr int kMaxImageWidthPx = 760;

/// Gives each picture wider than kMaxImageWidthPx that width (its height follows).
void fitImages(QTextBrowser& browser) {
    QTextDocument* document = browser.document();
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            if (!image.isValid() || image.hasProperty(QTextFormat::ImageWidth)) {
                continue;
            }
            const QVariant resource =
                document->resource(QTextDocument::ImageResource, QUrl(image.name()));
            const QImage picture = resource.value<QImage>();
            if (picture.isNull() || picture.width() <= kMaxImageWidthPx) {
                continue;
            }
            image.setWidth(kMaxImageWidthPx);
            image.setHeight(double(picture.height()) * kMaxImageWidthPx / picture.width());
            QTextCursor cursor(document);
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
    }
}

} // namespace

UserGuideWindow::UserGuideWindow(const QString& guide, QWidget* parent)
    : QWidget(parent, Qt::Window) {
    setWindowTitle(tr("DeltaLab user guide"));
    setObjectName(QStringLiteral("userGuideWindow"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QToolBar(this);
    m_browser = new QTextBrowser(this);
    m_browser->setOpenExternalLinks(true);
    m_browser->document()->setDocumentMargin(16);
    m_browser->setSearchPaths({QFileInfo(guide).absolutePath()});
    QAction* back = bar->addAction(tr("Back"), m_browser, &QTextBrowser::backward);
    QAction* forward = bar->addAction(tr("Forward"), m_browser, &QTextBrowser::forward);
    bar->addAction(tr("Contents"), m_browser, &QTextBrowser::home);
    back->setShortcut(QKeySequence::Back);
    forward->setShortcut(QKeySequence::Forward);
    back->setEnabled(false);
    forward->setEnabled(false);
    connect(m_browser, &QTextBrowser::backwardAvailable, back, &QAction::setEnabled);
    connect(m_browser, &QTextBrowser::forwardAvailable, forward, &QAction::setEnabled);
    connect(m_browser, &QTextBrowser::sourceChanged, this, &UserGuideWindow::onSourceChanged);
    layout->addWidget(bar);
    layout->addWidget(m_browser);
    m_browser->setSource(QUrl::fromLocalFile(guide), QTextDocument::MarkdownResource);
    resize(860, 720);
}

void UserGuideWindow::onSourceChanged(const QUrl& source) {
    Q_UNUSED(source);
    fitImages(*m_browser);
}

} // namespace deltalab::app
