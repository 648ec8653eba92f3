#include "HelpBrowser.h"

#include <QFile>
#include <QHBoxLayout>
#include <QListWidget>
#include <QSplitter>
#include <QStyle>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextFrame>
#include <QTextStream>
#include <QTextTable>
#include <QToolButton>
#include <QVBoxLayout>

namespace hsmc::ui {

namespace {
// The page's title is its first "# " heading; the file is tiny, so reading it is cheap.
QString titleOf(const QString& page)
{
    QFile file(QStringLiteral(":/help/%1.md").arg(page));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return page;
    QTextStream in(&file);
    while (!in.atEnd()) {
        const QString line = in.readLine().trimmed();
        if (line.startsWith(QLatin1String("# "))) return line.mid(2).trimmed();
    }
    return page;
}

QString pageOf(const QUrl& url)
{
    QString name = url.fileName();
    if (name.endsWith(QLatin1String(".md"))) name.chop(3);
    return name;
}

// The Markdown importer leaves code blocks (our equations) and tables unstyled; a tinted
// background sets the equations apart, and collapsed thin borders make the tables readable.
void polish(QTextDocument* doc)
{
    doc->setUndoRedoEnabled(false);
    QTextCursor cursor(doc);
    cursor.beginEditBlock();
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
        QTextBlockFormat f = b.blockFormat();
        if (!f.hasProperty(QTextFormat::BlockCodeFence) && !f.hasProperty(QTextFormat::BlockCodeLanguage)) continue;
        f.setBackground(QColor(0xf1, 0xf3, 0xf5));
        f.setLeftMargin(8);
        QTextCursor c(b);
        c.setBlockFormat(f);
    }
    for (QTextFrame* frame : doc->rootFrame()->childFrames()) {
        auto* table = qobject_cast<QTextTable*>(frame);
        if (!table) continue;
        QTextTableFormat tf = table->format();
        tf.setBorderCollapse(false);
        tf.setBorderStyle(QTextFrameFormat::BorderStyle_Solid);
        tf.setBorder(0.6);
        tf.setBorderBrush(QColor(0xce, 0xd4, 0xda));
        tf.setCellPadding(5);
        tf.setCellSpacing(0);
        table->setFormat(tf);
    }
    cursor.endEditBlock();
}

QToolButton* toolButton(QWidget* parent, QStyle::StandardPixmap icon, const QString& text, const QString& tip)
{
    auto* b = new QToolButton(parent);
    b->setIcon(parent->style()->standardIcon(icon));
    b->setText(text);
    b->setToolTip(tip);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setAutoRaise(true);
    return b;
}
}  // namespace

QStringList HelpBrowser::pages()
{
    return {QStringLiteral("index"),  QStringLiteral("method"),     QStringLiteral("parameters"),
            QStringLiteral("plants"), QStringLiteral("class-demo"), QStringLiteral("figures")};
}

QUrl HelpBrowser::pageUrl(const QString& page)
{
    return QUrl(QStringLiteral("qrc:/help/%1.md").arg(page));
}

HelpBrowser::HelpBrowser(QWidget* parent) : QWidget(parent)
{
    browser_ = new QTextBrowser(this);
    browser_->setOpenExternalLinks(true);  // the DOI link goes to the system browser
    browser_->setOpenLinks(true);
    browser_->setSearchPaths({QStringLiteral(":/help")});
    // Comfortable line length and a slightly larger default size: the manual is read on a
    // projector as often as on a laptop.
    QFont f = browser_->font();
    f.setPointSizeF(f.pointSizeF() * 1.1);
    browser_->setFont(f);
    browser_->document()->setDocumentMargin(14);

    contents_ = new QListWidget(this);
    contents_->setObjectName(QStringLiteral("helpContents"));
    for (const QString& page : pages()) {
        auto* item = new QListWidgetItem(titleOf(page), contents_);
        item->setData(Qt::UserRole, page);
    }
    contents_->setStyleSheet(QStringLiteral("QListWidget::item { padding: 5px 4px; }"));
    contents_->setMinimumWidth(150);
    contents_->setMaximumWidth(260);

    back_ = toolButton(this, QStyle::SP_ArrowBack, tr("Back"), tr("Previous page (Alt+Left)"));
    forward_ = toolButton(this, QStyle::SP_ArrowForward, tr("Forward"), tr("Next page (Alt+Right)"));
    home_ = toolButton(this, QStyle::SP_DirHomeIcon, tr("Contents"), tr("The index page"));
    back_->setShortcut(QKeySequence::Back);
    forward_->setShortcut(QKeySequence::Forward);
    auto* smaller = new QToolButton(this);
    smaller->setText(QStringLiteral("A−"));
    smaller->setToolTip(tr("Smaller text"));
    smaller->setAutoRaise(true);
    auto* larger = new QToolButton(this);
    larger->setText(QStringLiteral("A+"));
    larger->setToolTip(tr("Larger text (for a projector)"));
    larger->setAutoRaise(true);
    back_->setEnabled(false);
    forward_->setEnabled(false);

    auto* bar = new QHBoxLayout;
    bar->addWidget(back_);
    bar->addWidget(forward_);
    bar->addWidget(home_);
    bar->addStretch(1);
    bar->addWidget(smaller);
    bar->addWidget(larger);

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(contents_);
    split->addWidget(browser_);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setChildrenCollapsible(false);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(bar);
    layout->addWidget(split, 1);

    connect(back_, &QToolButton::clicked, browser_, &QTextBrowser::backward);
    connect(forward_, &QToolButton::clicked, browser_, &QTextBrowser::forward);
    connect(home_, &QToolButton::clicked, this, [this] { showPage(QStringLiteral("index")); });
    connect(smaller, &QToolButton::clicked, browser_, [this] { browser_->zoomOut(1); });
    connect(larger, &QToolButton::clicked, browser_, [this] { browser_->zoomIn(1); });
    connect(browser_, &QTextBrowser::backwardAvailable, back_, &QToolButton::setEnabled);
    connect(browser_, &QTextBrowser::forwardAvailable, forward_, &QToolButton::setEnabled);
    connect(browser_, &QTextBrowser::sourceChanged, this, &HelpBrowser::onSourceChanged);
    connect(contents_, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { showPage(item->data(Qt::UserRole).toString()); });
    connect(contents_, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { showPage(item->data(Qt::UserRole).toString()); });

    showPage(QStringLiteral("index"));
}

void HelpBrowser::showPage(const QString& page)
{
    const QString name = pages().contains(page) ? page : QStringLiteral("index");
    if (currentPage() == name && !browser_->document()->isEmpty()) return;
    browser_->setSource(pageUrl(name), QTextDocument::MarkdownResource);
}

QString HelpBrowser::currentPage() const
{
    return pageOf(browser_->source());
}

QString HelpBrowser::currentTitle() const
{
    return title_;
}

void HelpBrowser::onSourceChanged(const QUrl& url)
{
    const QString page = pageOf(url);
    title_ = titleOf(page);
    polish(browser_->document());
    // Keep the contents list in step with link clicks and back/forward, without re-navigating.
    const QSignalBlocker block(contents_);
    for (int i = 0; i < contents_->count(); ++i)
        if (contents_->item(i)->data(Qt::UserRole).toString() == page) contents_->setCurrentRow(i);
    emit pageChanged(page, title_);
}

}  // namespace hsmc::ui
