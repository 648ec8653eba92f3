// SPDX-License-Identifier: MIT
#include "HelpBrowser.h"

#include <QAbstractTextDocumentLayout>
#include <QEvent>
#include <QFile>
#include <QHBoxLayout>
#include <QHash>
#include <QImage>
#include <QImageReader>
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

#include <algorithm>

namespace hsmc::ui {

namespace {
// The equations are typeset at 12 pt (resources/help/equations/preamble.tex), and Qt's SVG
// plugin reports their size in the SVG's user units, TeX points. Computer Modern looks smaller
// than the sans-serif body font at the same size, so an equation's 12 pt are drawn as 1.2 body
// ems: its letters then match the words around it.
constexpr double kEquationPt = 12.0;
constexpr double kEquationEm = 1.2;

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

// A paragraph that holds nothing but images: a displayed equation.
bool isDisplay(const QTextBlock& b)
{
    bool any = false;
    for (auto it = b.begin(); !it.atEnd(); ++it) {
        const QTextFragment frag = it.fragment();
        if (frag.charFormat().isImageFormat())
            any = true;
        else if (!frag.text().trimmed().isEmpty())
            return false;
    }
    return any;
}

// The Markdown importer leaves code blocks and tables unstyled; a tinted background sets code
// apart, and collapsed thin borders make the tables readable. Displayed equations are centred
// with some air above and below, as in a textbook.
void polish(QTextDocument* doc)
{
    doc->setUndoRedoEnabled(false);
    QTextCursor cursor(doc);
    cursor.beginEditBlock();
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
        QTextBlockFormat f = b.blockFormat();
        if (isDisplay(b)) {
            f.setAlignment(Qt::AlignHCenter);
            f.setTopMargin(6);
            f.setBottomMargin(10);
            QTextCursor(b).setBlockFormat(f);
            continue;
        }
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
    return {QStringLiteral("index"),      QStringLiteral("method"),     QStringLiteral("conventions"),
            QStringLiteral("plants"),     QStringLiteral("cart-pole"),  QStringLiteral("furuta-pendulum"),
            QStringLiteral("parameters"), QStringLiteral("real-plant"), QStringLiteral("robustness"),
            QStringLiteral("tuning"),     QStringLiteral("class-demo"), QStringLiteral("figures"),
            QStringLiteral("design")};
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
    // The equations are dark ink on a transparent ground: the page stays light whatever the
    // desktop's colour scheme, so they read everywhere.
    QPalette pal = browser_->palette();
    pal.setColor(QPalette::Base, Qt::white);
    pal.setColor(QPalette::Text, QColor(0x21, 0x25, 0x29));
    pal.setColor(QPalette::Link, QColor(0x0b, 0x57, 0xd0));
    browser_->setPalette(pal);
    applyTextSize();
    browser_->document()->setDocumentMargin(14);

    contents_ = new QListWidget(this);
    contents_->setObjectName(QStringLiteral("helpContents"));
    for (const QString& page : pages()) {
        auto* item = new QListWidgetItem(titleOf(page), contents_);
        item->setData(Qt::UserRole, page);
    }
    contents_->setStyleSheet(QStringLiteral("QListWidget::item { padding: 5px 4px; }"));
    fitContents();

    back_ = toolButton(this, QStyle::SP_ArrowBack, tr("Back"), tr("Previous page (Alt+Left)"));
    forward_ = toolButton(this, QStyle::SP_ArrowForward, tr("Forward"), tr("Next page (Alt+Right)"));
    home_ = toolButton(this, QStyle::SP_DirHomeIcon, tr("Contents"), tr("The index page"));
    back_->setShortcut(QKeySequence::Back);
    forward_->setShortcut(QKeySequence::Forward);
    auto* smaller = new QToolButton(this);
    smaller->setObjectName(QStringLiteral("helpSmaller"));
    smaller->setText(QStringLiteral("A−"));
    smaller->setToolTip(tr("Smaller text"));
    smaller->setAutoRaise(true);
    auto* larger = new QToolButton(this);
    larger->setObjectName(QStringLiteral("helpLarger"));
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
    connect(smaller, &QToolButton::clicked, this, [this] {
        if (browser_->font().pointSizeF() - 1.0 < 6.0) return;  // stays readable
        --textSteps_;
        applyTextSize();
    });
    connect(larger, &QToolButton::clicked, this, [this] {
        ++textSteps_;
        applyTextSize();
    });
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

void HelpBrowser::changeEvent(QEvent* event)
{
    // The application font changed (presentation mode): the text and its equations follow.
    if (event->type() == QEvent::FontChange) {
        applyTextSize();
        fitContents();
    }
    QWidget::changeEvent(event);
}

void HelpBrowser::applyTextSize()
{
    // Comfortable reading size: a little larger than the rest of the window, since the manual
    // is read on a projector as often as on a laptop.
    QFont f = font();
    const double base = f.pointSizeF() > 0 ? f.pointSizeF() : 9.0;
    f.setPointSizeF(base * 1.1 + textSteps_);
    if (f == browser_->font()) return;
    browser_->setFont(f);
    fitEquations();
}

void HelpBrowser::fitContents()
{
    // Wide enough for every title at the current font (presentation mode makes them longer).
    if (!contents_) return;
    const int titles = contents_->sizeHintForColumn(0) + 2 * contents_->frameWidth() + 12;
    contents_->setMinimumWidth(std::clamp(titles, 150, 420));
    contents_->setMaximumWidth(std::max(260, contents_->minimumWidth()));
}

double HelpBrowser::equationScale() const
{
    const QFont f = browser_->font();
    const double em = f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * browser_->logicalDpiY() / 72.0;
    return kEquationEm * em / kEquationPt;
}

void HelpBrowser::fitEquations()
{
    QTextDocument* doc = browser_->document();
    // QTextDocument multiplies an image's size by its paint device's logical DPI / 96; our sizes
    // are already in that device's pixels, so they are given to it divided by that factor.
    const QPaintDevice* device = doc->documentLayout()->paintDevice();
    const double dpiScale = device ? device->logicalDpiY() / 96.0 : 1.0;
    const double scale = equationScale();
    const qreal dpr = browser_->devicePixelRatioF();

    struct Image {
        int position, length;
        QTextImageFormat format;
    };
    QList<Image> images;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment frag = it.fragment();
            if (!frag.charFormat().isImageFormat()) continue;
            const QTextImageFormat f = frag.charFormat().toImageFormat();
            if (f.name().endsWith(QLatin1String(".svg"), Qt::CaseInsensitive))
                images.append({frag.position(), frag.length(), f});
        }
    if (images.isEmpty()) return;

    QHash<QString, QSizeF> sizes;  // logical size per image name, each rendered once
    QTextCursor cursor(doc);
    cursor.beginEditBlock();
    for (Image& img : images) {
        const QString name = img.format.name();
        auto size = sizes.constFind(name);
        if (size == sizes.constEnd()) {
            const QUrl url = browser_->source().resolved(QUrl(name));
            QImageReader reader(url.scheme() == QLatin1String("qrc") ? QLatin1Char(':') + url.path()
                                                                     : url.toLocalFile());
            const QSize natural = reader.size();
            QSizeF logical;
            if (natural.isValid()) {
                logical = QSizeF(natural) * scale;
                reader.setScaledSize((logical * dpr).toSize());
                QImage rendered = reader.read();
                if (!rendered.isNull()) {
                    rendered.setDevicePixelRatio(dpr);
                    // Under the name as written and as resolved: the document looks up either.
                    doc->addResource(QTextDocument::ImageResource, QUrl(name), rendered);
                    doc->addResource(QTextDocument::ImageResource, url, rendered);
                } else {
                    logical = QSizeF();
                }
            }
            size = sizes.insert(name, logical);  // an unreadable image is left to Qt (and the tests)
        }
        if (size->isEmpty()) continue;
        img.format.setWidth(size->width() / dpiScale);
        img.format.setHeight(size->height() / dpiScale);
        // The alt text is the equation in words: a tooltip for whoever wants to copy it.
        const QString alt = img.format.stringProperty(QTextFormat::ImageAltText);
        if (!alt.isEmpty()) img.format.setToolTip(alt);
        QTextCursor c(doc);
        c.setPosition(img.position);
        c.setPosition(img.position + img.length, QTextCursor::KeepAnchor);
        c.setCharFormat(img.format);
    }
    cursor.endEditBlock();
}

void HelpBrowser::onSourceChanged(const QUrl& url)
{
    const QString page = pageOf(url);
    title_ = titleOf(page);
    polish(browser_->document());
    fitEquations();
    // Keep the contents list in step with link clicks and back/forward, without re-navigating.
    const QSignalBlocker block(contents_);
    for (int i = 0; i < contents_->count(); ++i)
        if (contents_->item(i)->data(Qt::UserRole).toString() == page) contents_->setCurrentRow(i);
    emit pageChanged(page, title_);
}

}  // namespace hsmc::ui
