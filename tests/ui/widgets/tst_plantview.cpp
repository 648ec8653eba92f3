// SPDX-License-Identifier: MIT
// PlantView: it renders both plants, the mapping from metres to pixels is one fixed scale, and
// the link tip is drawn where Plant::pose() puts it (checked on the pixels of a grab()).
#include "Palette.h"
#include "PlantView.h"
#include "plants/Plant.h"

#include <QImage>
#include <QtTest>

#include <cmath>

using hsmc::core::Point2;
using hsmc::core::State;
using hsmc::ui::PlantView;

namespace {
bool near(QColor a, QColor b, int tol = 40)
{
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}
QColor pixel(const QImage& img, QPointF p)
{
    return img.pixelColor(qRound(p.x()), qRound(p.y()));
}
}  // namespace

class TestPlantView : public QObject {
    Q_OBJECT
private slots:
    void rendersWithoutPlant();
    void tipIsWherePoseSays_data();
    void tipIsWherePoseSays();
    void scaleIsFixedAndIsotropic();
    void cartStaysInView();
    void effortChangesPixels();
    void smallSizeStillRenders();
    void labelsNeverOverlap_data();
    void labelsNeverOverlap();
};

void TestPlantView::rendersWithoutPlant()
{
    PlantView v;
    v.resize(200, 150);
    const QImage img = v.grab().toImage();
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), QSize(200, 150));
}

void TestPlantView::tipIsWherePoseSays_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<State>("x");
    QTest::addColumn<QColor>("accent");
    QTest::newRow("pendubot upright") << "pendubot" << State{}
                                      << hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrsmc"));
    QTest::newRow("pendubot tilted") << "pendubot" << State{0.6, 0, -1.1, 0, 0, 0}
                                     << hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrfsmc"));
    QTest::newRow("pendubot hanging") << "pendubot" << State{-3.0, 0, 0.4, 0, 0, 0}
                                      << hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrsmc"));
    QTest::newRow("cart paper x0") << "cart-double-pendulum" << State{-0.1, 0, 0.1, 0, 0.1, 0}
                                   << hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrfsmc"));
    QTest::newRow("cart tilted") << "cart-double-pendulum" << State{0.5, 0, -0.7, 0, -0.05, 0}
                                 << hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrsmc"));
}

void TestPlantView::tipIsWherePoseSays()
{
    QFETCH(QString, plant);
    QFETCH(State, x);
    QFETCH(QColor, accent);
    const auto p = hsmc::core::makePlant(plant.toStdString());
    PlantView v;
    v.resize(480, 380);
    v.setPlant(p);
    v.setAccent(accent);
    v.setTitle(QStringLiteral("HRSMC"));
    v.setState(x, 0.0, 1.25);
    const QImage img = v.grab().toImage();
    QVERIFY(!img.isNull());

    const auto pose = p->pose(x);
    const QPointF tip = v.toWidget(pose.chain[pose.chainSize - 1]);
    QVERIFY(QRectF(img.rect()).contains(tip));
    // The tip disc is filled with the accent colour.
    QVERIFY2(near(pixel(img, tip), accent), qPrintable(pixel(img, tip).name()));
    // An elbow joint is drawn white where pose() puts joint 1.
    const QPointF elbow = v.toWidget(pose.chain[1]);
    QVERIFY2(near(pixel(img, elbow), Qt::white, 30), qPrintable(pixel(img, elbow).name()));
    // Past the tip along the last link there is no link: not the accent colour.
    const QPointF prev = v.toWidget(pose.chain[pose.chainSize - 2]);
    QPointF dir = tip - prev;
    dir /= std::hypot(dir.x(), dir.y());
    const QPointF beyond = tip + dir * (v.tipRadius() + 12.0);
    QVERIFY(!near(pixel(img, beyond), accent, 25));
}

void TestPlantView::scaleIsFixedAndIsotropic()
{
    const auto p = hsmc::core::makePlant("pendubot");
    PlantView v;
    v.resize(400, 400);
    v.setPlant(p);
    const double ppm = v.pixelsPerMetre();
    QVERIFY(ppm > 0);
    // The whole reach fits in a full circle around the pivot.
    QVERIFY(2.0 * p->reach() * ppm <= 400.0);
    v.setState(State{1.0, 0, 1.0, 0, 0, 0}, 0.5, 0.1);
    QCOMPARE(v.pixelsPerMetre(), ppm);
    const QPointF o = v.toWidget({0, 0}), a = v.toWidget({0.1, 0.2});
    QCOMPARE(a.x() - o.x(), 0.1 * ppm);
    QCOMPARE(o.y() - a.y(), 0.2 * ppm);  // y up in the world, down on screen
}

void TestPlantView::cartStaysInView()
{
    const auto p = hsmc::core::makePlant("cart-double-pendulum");
    PlantView v;
    v.resize(480, 300);
    v.setPlant(p);
    v.setAccent(hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrsmc")));
    for (double xc : {0.0, 0.3, 1.5, -2.0}) {
        State x{};
        x[4] = xc;
        v.setState(x, 5.0, 0.0);
        const auto pose = p->pose(x);
        const QPointF cart = v.toWidget(pose.chain[0]);
        QVERIFY2(cart.x() > 0 && cart.x() < v.width(), qPrintable(QString::number(xc)));
        const QImage img = v.grab().toImage();
        QVERIFY(near(pixel(img, v.toWidget(pose.chain[2])),
                     hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrsmc"))));
    }
}

void TestPlantView::effortChangesPixels()
{
    for (const char* id : {"pendubot", "cart-double-pendulum"}) {
        PlantView v;
        v.resize(400, 320);
        v.setPlant(hsmc::core::makePlant(id));
        v.setState(State{}, 0.0, 0.0);
        const QImage none = v.grab().toImage();
        v.setState(State{}, v.effortScale(), 0.0);
        const QImage some = v.grab().toImage();
        // Count red effort pixels: there are none without effort and many with it.
        auto reds = [](const QImage& img) {
            int n = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x)
                    if (near(img.pixelColor(x, y), hsmc::ui::palette::effort(), 20)) ++n;
            return n;
        };
        QVERIFY2(reds(some) > reds(none) + 100, id);
    }
}

void TestPlantView::smallSizeStillRenders()
{
    const auto p = hsmc::core::makePlant("pendubot");
    PlantView v;
    v.resize(120, 90);
    v.setPlant(p);
    v.setAccent(hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrfsmc")));
    v.setState(State{}, 0.3, 0.0);
    const QImage img = v.grab().toImage();
    const QPointF tip = v.toWidget(p->pose(State{}).chain[2]);
    QVERIFY(near(pixel(img, tip), hsmc::ui::palette::laneColour(hsmc::core::controllerKind("hrfsmc"))));
}

void TestPlantView::labelsNeverOverlap_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<int>("width");
    // From a 1024-px screen's narrow dock (the cart's "x = −0.500 m" ran into "F = −45.67 N")
    // to a projector's wide one.
    for (const QString& p : {QStringLiteral("cart-double-pendulum"), QStringLiteral("pendubot")})
        for (int w : {170, 200, 240, 300, 420, 800})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2 px").arg(p).arg(w))) << p << w;
}

void TestPlantView::labelsNeverOverlap()
{
    QFETCH(QString, plant);
    QFETCH(int, width);
    hsmc::ui::PlantView v;
    v.setPlant(hsmc::core::makePlant(plant.toStdString()));
    v.setTitle(QStringLiteral("HRFSMC"));
    hsmc::core::State x{};
    x[4] = -0.5;  // the cart half a metre left (ignored by the Pendubot's four states)
    v.setState(x, -45.67, 123.456);
    v.resize(width, 300);
    v.show();  // the fonts follow the size the widget is shown at
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    const std::vector<QRectF> boxes = v.labelRects();
    QVERIFY(boxes.size() >= 3);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        QVERIFY2(QRectF(v.rect()).adjusted(-4, -2, 4, 2).contains(boxes[i]), qPrintable(QString::number(i)));
        for (std::size_t j = i + 1; j < boxes.size(); ++j)
            QVERIFY2(!boxes[i].intersects(boxes[j]), qPrintable(QStringLiteral("labels %1 and %2").arg(i).arg(j)));
    }
}

QTEST_MAIN(TestPlantView)
#include "tst_plantview.moc"
