// SPDX-License-Identifier: MIT
// HelpBrowser: every page loads from the resources with text and a title, the contents list and
// showPage() navigate, back/forward work, every internal link resolves to a page that exists,
// every image resolves to a legible picture, and the equations grow with the text (A+,
// presentation mode) while staying sharp.
#include "HelpBrowser.h"

#include <QApplication>
#include <QDirIterator>
#include <QFile>
#include <QImageReader>
#include <QListWidget>
#include <QSignalSpy>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextFragment>
#include <QToolButton>
#include <QtTest>
#include "Near.h"

#include <cmath>

using hsmc::ui::HelpBrowser;

namespace {
// Every anchor in the document, by walking its text fragments.
QStringList links(const QTextDocument* doc)
{
    QStringList out;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextCharFormat f = it.fragment().charFormat();
            if (f.isAnchor() && !f.anchorHref().isEmpty() && !out.contains(f.anchorHref())) out << f.anchorHref();
        }
    return out;
}

// Every image in the document: its format (name, the size it is laid out at, alt text).
QList<QTextImageFormat> images(const QTextDocument* doc)
{
    QList<QTextImageFormat> out;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it)
            if (it.fragment().charFormat().isImageFormat()) out << it.fragment().charFormat().toImageFormat();
    return out;
}

// The picture the document will draw for an image name.
QImage resolved(QTextDocument* doc, const QString& name)
{
    const QVariant v = doc->resource(QTextDocument::ImageResource, QUrl(name));
    if (v.userType() == QMetaType::QImage) return v.value<QImage>();
    if (v.userType() == QMetaType::QPixmap) return v.value<QPixmap>().toImage();
    if (v.userType() == QMetaType::QByteArray) return QImage::fromData(v.toByteArray());
    return {};
}

// The body text's em in pixels.
double emPx(const QTextBrowser* b)
{
    const QFont f = b->font();
    return f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * b->logicalDpiY() / 72.0;
}

double width(QTextDocument* doc, const QString& name)
{
    return resolved(doc, name).deviceIndependentSize().width();
}
}  // namespace

class TestHelpBrowser : public QObject {
    Q_OBJECT
private slots:
    void contractPagesExist();
    void everyPageLoads_data();
    void everyPageLoads();
    void internalLinksResolve_data() { everyPageLoads_data(); }
    void internalLinksResolve();
    void contentsListNavigates();
    void backAndForward();
    void unknownPageShowsIndex();
    void iconsExist();
    void svgPluginAvailable();
    void everyImageResolves_data() { everyPageLoads_data(); }
    void everyImageResolves();
    void methodPageShowsEquations();
    void everyEquationIsShown();
    void equationsFollowTheTextSize();
    void equationsFollowPresentationMode();
    void pageIsLightWhateverTheScheme();
    void contentsShowWholeTitles();
};

void TestHelpBrowser::contractPagesExist()
{
    // The pages named in WidgetsApi.md (the lab window's Help menu uses them).
    for (const char* p : {"index", "method", "conventions", "parameters", "real-plant", "robustness", "tuning",
                          "class-demo", "figures", "plants", "design"}) {
        QVERIFY2(HelpBrowser::pages().contains(QString::fromLatin1(p)), p);
        QVERIFY2(QFile::exists(QStringLiteral(":/help/%1.md").arg(QLatin1String(p))), p);
    }
}

void TestHelpBrowser::everyPageLoads_data()
{
    QTest::addColumn<QString>("page");
    for (const QString& p : HelpBrowser::pages()) QTest::newRow(qPrintable(p)) << p;
}

void TestHelpBrowser::everyPageLoads()
{
    QFETCH(QString, page);
    HelpBrowser h;
    QSignalSpy spy(&h, &HelpBrowser::pageChanged);
    h.showPage(page);
    QCOMPARE(h.currentPage(), page);
    QVERIFY(!h.currentTitle().isEmpty());
    QVERIFY(h.currentTitle() != page);  // a real heading, not the fallback
    const QString text = h.browser()->toPlainText();
    QVERIFY2(text.size() > 400, qPrintable(page));
    QVERIFY(text.contains(h.currentTitle()));
    // Markdown was rendered, not shown raw: no heading hashes or link brackets survive.
    QVERIFY(!text.contains(QStringLiteral("\n# ")));
    QVERIFY(!text.contains(QStringLiteral("](")));
    if (page != QStringLiteral("index")) QCOMPARE(spy.count(), 1);
}

void TestHelpBrowser::internalLinksResolve()
{
    QFETCH(QString, page);
    HelpBrowser h;
    h.showPage(page);
    const QStringList hrefs = links(h.browser()->document());
    if (page == QStringLiteral("index")) QVERIFY(hrefs.size() >= 5);  // the contents
    for (const QString& href : hrefs) {
        const QUrl url = h.browser()->source().resolved(QUrl(href));
        if (url.scheme() == QStringLiteral("http") || url.scheme() == QStringLiteral("https")) continue;
        QCOMPARE(url.scheme(), QStringLiteral("qrc"));
        QVERIFY2(QFile::exists(QLatin1Char(':') + url.path()), qPrintable(page + " -> " + href));
        // Following the link lands on that page with its title.
        HelpBrowser follow;
        follow.showPage(page);
        follow.browser()->setSource(QUrl(href));
        QCOMPARE(follow.currentPage(), url.fileName().chopped(3));
        QVERIFY(!follow.currentTitle().isEmpty());
        QVERIFY(follow.browser()->toPlainText().size() > 400);
    }
}

void TestHelpBrowser::contentsListNavigates()
{
    HelpBrowser h;
    auto* list = h.findChild<QListWidget*>(QStringLiteral("helpContents"));
    QVERIFY(list);
    QCOMPARE(list->count(), HelpBrowser::pages().size());
    h.resize(800, 600);
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    for (int i = 0; i < list->count(); ++i) {
        const QRect r = list->visualItemRect(list->item(i));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, r.center());
        QCOMPARE(h.currentPage(), HelpBrowser::pages().at(i));
        QCOMPARE(list->currentRow(), i);
    }
}

void TestHelpBrowser::backAndForward()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    h.showPage(QStringLiteral("figures"));
    QVERIFY(h.browser()->isBackwardAvailable());
    h.browser()->backward();
    QCOMPARE(h.currentPage(), QStringLiteral("method"));
    h.browser()->forward();
    QCOMPARE(h.currentPage(), QStringLiteral("figures"));
}

void TestHelpBrowser::unknownPageShowsIndex()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    h.showPage(QStringLiteral("no-such-page"));
    QCOMPARE(h.currentPage(), QStringLiteral("index"));
}

void TestHelpBrowser::iconsExist()
{
    for (const char* n : {"hsmc-lab", "run", "pause", "step", "reset"})
        QVERIFY2(QFile::exists(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(n))), n);
}

void TestHelpBrowser::svgPluginAvailable()
{
    // The equations are SVGs drawn by Qt's SVG image plugin (Debian: libqt6svg6).
    QVERIFY2(QImageReader::supportedImageFormats().contains("svg"),
             "Qt's SVG image format plugin is missing (install libqt6svg6)");
}

void TestHelpBrowser::everyImageResolves()
{
    QFETCH(QString, page);
    HelpBrowser h;
    h.showPage(page);
    QTextDocument* doc = h.browser()->document();
    const double em = emPx(h.browser());
    QVERIFY(em >= 8.0);
    for (const QTextImageFormat& f : images(doc)) {
        const QString name = f.name();
        const QImage img = resolved(doc, name);
        QVERIFY2(!img.isNull(), qPrintable(page + ": " + name + " does not load"));
        // Sensible on a laptop and a projector: taller than a letter of the text around it,
        // narrower than a 1080p screen, and drawn at its own resolution (sharp, not stretched).
        // An equation stays within 20 lines of text; a plant figure (drawings/) within 45, so it
        // fits a 768-pixel-high screen with the page's heading above it.
        const QSizeF logical = img.deviceIndependentSize();
        const double tallest = (name.contains(QLatin1String("drawings/")) ? 45 : 20) * em;
        QVERIFY2(
            logical.height() >= em && logical.height() <= tallest,
            qPrintable(QString("%1: %2 is %3 px tall, text em %4 px").arg(page, name).arg(logical.height()).arg(em)));
        QVERIFY2(logical.width() >= 2 * em && logical.width() <= 1000,
                 qPrintable(QString("%1: %2 is %3 px wide").arg(page, name).arg(logical.width())));
        if (name.endsWith(QLatin1String(".svg"))) {
            QVERIFY2(std::abs(f.width() - logical.width()) <= 1.0 && std::abs(f.height() - logical.height()) <= 1.0,
                     qPrintable(page + ": " + name + " is laid out at another size than it was drawn"));
            QVERIFY2(!f.stringProperty(QTextFormat::ImageAltText).isEmpty(),
                     qPrintable(page + ": " + name + " has no text alternative"));
        }
        // Dark ink on a clear ground: some opaque dark pixels, and most of the picture clear. A
        // plant figure is drawn in the lanes' colours rather than black: its ink is any opaque
        // pixel darker than the ground.
        const QImage argb = img.convertToFormat(QImage::Format_ARGB32);
        const int inkGray = name.contains(QLatin1String("drawings/")) ? 200 : 80;
        qint64 ink = 0, clear = 0;
        for (int y = 0; y < argb.height(); ++y) {
            const auto* line = reinterpret_cast<const QRgb*>(argb.constScanLine(y));
            for (int x = 0; x < argb.width(); ++x) {
                if (qAlpha(line[x]) > 160 && qGray(line[x]) < inkGray) ++ink;
                if (qAlpha(line[x]) < 40 || qGray(line[x]) > 200) ++clear;
            }
        }
        const qint64 all = qint64(argb.width()) * argb.height();
        QVERIFY2(ink > all / 100, qPrintable(page + ": " + name + " has almost no dark ink"));
        QVERIFY2(clear > all / 2, qPrintable(page + ": " + name + " has no clear ground"));
    }
}

void TestHelpBrowser::methodPageShowsEquations()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    QStringList names;
    for (const QTextImageFormat& f : images(h.browser()->document()))
        if (!names.contains(f.name())) names << f.name();
    // The method's displays, among them the law, the Lyapunov inequality, the fuzzy gain, the
    // chattering amplitude and the slope bounds.
    QVERIFY2(names.size() >= 18, qPrintable(names.join(' ')));
    for (const char* eq :
         {"method-plant-class", "method-sn", "method-law", "method-lumped-bound", "method-lyapunov", "method-fuzzy-eta",
          "method-fuzzy-sat", "method-chattering", "method-bounds-pendubot", "method-bounds-cart"})
        QVERIFY2(names.contains(QStringLiteral("equations/%1.svg").arg(QLatin1String(eq))), eq);
    // Typeset, not ASCII: no code block is left on the page.
    for (QTextBlock b = h.browser()->document()->begin(); b.isValid(); b = b.next())
        QVERIFY2(!b.blockFormat().hasProperty(QTextFormat::BlockCodeFence), qPrintable(b.text()));
}

void TestHelpBrowser::everyEquationIsShown()
{
    // Every SVG compiled into :/help/equations is used by some page (no stale leftovers), and
    // every page's image is one of them or another resource that exists.
    QStringList used;
    for (const QString& page : HelpBrowser::pages()) {
        HelpBrowser h;
        h.showPage(page);
        for (const QTextImageFormat& f : images(h.browser()->document())) {
            const QUrl url = h.browser()->source().resolved(QUrl(f.name()));
            QVERIFY2(QFile::exists(QLatin1Char(':') + url.path()), qPrintable(page + ": " + f.name()));
            used << url.path();
        }
    }
    int count = 0;
    for (QDirIterator it(QStringLiteral(":/help/equations"), {QStringLiteral("*.svg")}); it.hasNext();) {
        const QString path = it.next().mid(1);  // ":/help/…" → "/help/…"
        QVERIFY2(used.contains(path), qPrintable(path + " is on no page"));
        ++count;
    }
    QVERIFY(count >= 25);
}

void TestHelpBrowser::equationsFollowTheTextSize()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    auto* larger = h.findChild<QToolButton*>(QStringLiteral("helpLarger"));
    auto* smaller = h.findChild<QToolButton*>(QStringLiteral("helpSmaller"));
    QVERIFY(larger && smaller);
    h.resize(900, 700);
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    const QString law = QStringLiteral("equations/method-law.svg");
    QTextDocument* doc = h.browser()->document();
    const double em0 = emPx(h.browser()), w0 = width(doc, law);
    QVERIFY(w0 > 0);
    for (int i = 0; i < 4; ++i) QTest::mouseClick(larger, Qt::LeftButton);
    const double em1 = emPx(h.browser()), w1 = width(doc, law);
    QVERIFY2(em1 > em0 * 1.2, qPrintable(QString("text em %1 → %2 px").arg(em0).arg(em1)));
    // The equation grows in proportion with the text (within a pixel's rounding).
    HSMC_COMPARE_NEAR(w1 / w0, em1 / em0, 0.02,
                      QString("law %1 → %2 px while the text went %3 → %4 px").arg(w0).arg(w1).arg(em0).arg(em1));
    // The laid-out size follows too, and A− goes back.
    for (const QTextImageFormat& f : images(doc))
        if (f.name() == law) HSMC_COMPARE_NEAR(f.width(), w1, 1.0);
    for (int i = 0; i < 4; ++i) QTest::mouseClick(smaller, Qt::LeftButton);
    HSMC_COMPARE_NEAR(emPx(h.browser()), em0, 0.01);
    HSMC_COMPARE_NEAR(width(doc, law), w0, 1.0);
    // Another page after zooming is drawn at the new size straight away.
    for (int i = 0; i < 4; ++i) QTest::mouseClick(larger, Qt::LeftButton);
    h.showPage(QStringLiteral("plants"));
    h.showPage(QStringLiteral("method"));
    HSMC_COMPARE_NEAR(width(h.browser()->document(), law), w1, 1.0);
}

void TestHelpBrowser::equationsFollowPresentationMode()
{
    // Presentation mode (F5) enlarges the application font by 1.4; the help text and its
    // equations follow it.
    const QFont original = QApplication::font();
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    const QString law = QStringLiteral("equations/method-law.svg");
    const double em0 = emPx(h.browser()), w0 = width(h.browser()->document(), law);
    QFont big = original;
    big.setPointSizeF(original.pointSizeF() * 1.4);
    QApplication::setFont(big);  // the widgets hear of it through the event loop
    QTRY_VERIFY2(std::abs(emPx(h.browser()) / em0 - 1.4) < 0.05,
                 qPrintable(QString("text em %1 → %2 px").arg(em0).arg(emPx(h.browser()))));
    const double em1 = emPx(h.browser()), w1 = width(h.browser()->document(), law);
    QApplication::setFont(original);
    HSMC_COMPARE_NEAR(w1 / w0, em1 / em0, 0.02, QString("law %1 → %2 px").arg(w0).arg(w1));
    QTRY_VERIFY(std::abs(emPx(h.browser()) - em0) < 0.01);  // and back
    HSMC_COMPARE_NEAR(width(h.browser()->document(), law), w0, 1.0);
}

void TestHelpBrowser::pageIsLightWhateverTheScheme()
{
    // The equations are dark ink: the page must stay light under a dark desktop palette too.
    const QPalette original = QApplication::palette();
    QPalette dark = original;
    dark.setColor(QPalette::Base, QColor(0x20, 0x20, 0x20));
    dark.setColor(QPalette::Text, QColor(0xee, 0xee, 0xee));
    QApplication::setPalette(dark);
    HelpBrowser h;
    const QPalette p = h.browser()->palette();
    QApplication::setPalette(original);
    QVERIFY(p.color(QPalette::Base).lightness() > 230);
    QVERIFY(p.color(QPalette::Text).lightness() < 80);
}

void TestHelpBrowser::contentsShowWholeTitles()
{
    // At the normal size and in presentation mode, no page title in the contents is cut off.
    const QFont original = QApplication::font();
    for (double factor : {1.0, 1.4}) {
        QFont f = original;
        f.setPointSizeF(original.pointSizeF() * factor);
        QApplication::setFont(f);
        HelpBrowser h;
        h.resize(900, 720);
        h.show();
        QVERIFY(QTest::qWaitForWindowExposed(&h));
        auto* list = h.findChild<QListWidget*>(QStringLiteral("helpContents"));
        QVERIFY(list);
        QTRY_COMPARE(list->font().pointSizeF(), f.pointSizeF());
        for (int i = 0; i < list->count(); ++i) {
            const int needed = list->fontMetrics().horizontalAdvance(list->item(i)->text());
            QVERIFY2(list->viewport()->width() >= needed,
                     qPrintable(QString("×%1: \"%2\" needs %3 px, the list shows %4")
                                    .arg(factor)
                                    .arg(list->item(i)->text())
                                    .arg(needed)
                                    .arg(list->viewport()->width())));
        }
    }
    QApplication::setFont(original);
}

QTEST_MAIN(TestHelpBrowser)
#include "tst_helpbrowser.moc"
