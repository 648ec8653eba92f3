// SPDX-License-Identifier: MIT
// PlantView draws what a plant's pose declares, whatever the plant: every plant of the registry,
// a chain of three rods on a cart, and a plant that moves in space (a rotary pendulum) as a side
// view and a top view in the same widget — each checked on the pixels of a grab() at positions
// worked out by hand from the geometry.
#include "Palette.h"
#include "PlantView.h"
#include "TestChainPlant.h"
#include "plants/Plant.h"

#include <QImage>
#include <QtTest>

#include <cmath>

using hsmc::core::State;
using hsmc::test::TestChainPlant;
using hsmc::ui::PlantView;

namespace {
const QColor kAccent(0x1f, 0x77, 0xb4);

bool near(QColor a, QColor b, int tol = 40)
{
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol &&
           std::abs(a.blue() - b.blue()) <= tol;
}
QColor pixel(const QImage& img, QPointF p)
{
    return img.pixelColor(qRound(p.x()), qRound(p.y()));
}
int accentPixels(const QImage& img, const QRectF& where)
{
    int n = 0;
    const QRect r = where.toAlignedRect().intersected(img.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            if (near(img.pixelColor(x, y), kAccent, 25)) ++n;
    return n;
}
}  // namespace

class TestPlantViewAny : public QObject {
    Q_OBJECT
private slots:
    void everyRegisteredPlantDraws_data()
    {
        QTest::addColumn<QString>("plant");
        for (const std::string& id : hsmc::core::plantIds()) QTest::newRow(id.c_str()) << QString::fromStdString(id);
    }
    void everyRegisteredPlantDraws()
    {
        QFETCH(QString, plant);
        const auto p = hsmc::core::makePlant(plant.toStdString());
        PlantView v;
        v.resize(480, 380);
        v.setPlant(p);
        v.setAccent(kAccent);
        v.setTitle(QStringLiteral("Lane"));
        State x{};
        x[0] = 0.3;  // the first coordinate tilted: every plant's first subsystem is an angle
        v.setState(x, 0.5 * v.effortScale(), 1.0);
        const QImage img = v.grab().toImage();
        const auto pose = p->pose(x);
        QVERIFY(pose.chainSize >= 2);
        QCOMPARE(v.spatial(), pose.spatial);
        // The tip disc is where the pose puts it, in each view the plant is drawn in.
        const QPointF tip = v.toWidget(pose.chain[pose.chainSize - 1]);
        QVERIFY2(near(pixel(img, tip), kAccent), qPrintable(pixel(img, tip).name()));
        if (pose.spatial) {
            const auto t = pose.chain3[pose.chainSize - 1];
            const QPointF top = v.toTopView({t.x, t.y});
            QVERIFY(v.topPane().contains(top));
            QVERIFY2(near(pixel(img, top), kAccent), qPrintable(pixel(img, top).name()));
        }
        QVERIFY(accentPixels(img, img.rect()) > 200);
    }

    void threeRodsOnACart()
    {
        // Every rod tilted by 0.2 rad, the cart at 0.1 m: joint i at (0.1 + i·0.15·sin 0.2, i·0.15·cos 0.2).
        auto p = std::make_shared<TestChainPlant>(TestChainPlant::Shape::CartThreeRods);
        PlantView v;
        v.resize(480, 380);
        v.setPlant(p);
        v.setAccent(kAccent);
        v.setState(State{0.2, 0, 0.1, 0}, 0.0, 0.0);
        const QImage img = v.grab().toImage();
        const QPointF tip = v.toWidget({0.1 + 3 * 0.15 * 0.198669, 3 * 0.15 * 0.980067});
        QVERIFY2(near(pixel(img, tip), kAccent), qPrintable(pixel(img, tip).name()));
        for (int i = 1; i < 3; ++i) {  // the two joints between the rods: white
            const QPointF j = v.toWidget({0.1 + i * 0.15 * 0.198669, i * 0.15 * 0.980067});
            QVERIFY2(near(pixel(img, j), Qt::white, 30), qPrintable(QString::number(i)));
        }
        // The middle of the second rod is a link (one of the accent's two shades), not the ground.
        const QPointF mid = v.toWidget({0.1 + 1.5 * 0.15 * 0.198669, 1.5 * 0.15 * 0.980067});
        QVERIFY(!near(pixel(img, mid), hsmc::ui::palette::ground(), 10));
    }

    void spatialPlantHasASideAndATopView_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("beside");
        QTest::newRow("wide: side by side") << QSize(640, 320) << true;
        QTest::newRow("tall: stacked") << QSize(300, 620) << false;
        QTest::newRow("projector") << QSize(1100, 560) << true;
    }
    void spatialPlantHasASideAndATopView()
    {
        QFETCH(QSize, size);
        QFETCH(bool, beside);
        auto p = std::make_shared<TestChainPlant>(TestChainPlant::Shape::Rotary);
        PlantView v;
        v.setPlant(p);
        v.setAccent(kAccent);
        v.setTitle(QStringLiteral("HRSMC"));
        v.resize(size);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        // Arm at 0.5 rad, pendulum tilted 0.4 rad. By hand: arm tip (0.2 cos 0.5, 0.2 sin 0.5, 0) =
        // (0.175517, 0.095885, 0); the pendulum adds 0.3 sin 0.4 = 0.116826 perpendicular to the arm,
        // (−0.116826 sin 0.5, 0.116826 cos 0.5) = (−0.056009, 0.102525), and 0.3 cos 0.4 = 0.276318 up.
        v.setState(State{0.4, 0, 0.5, 0}, 0.05, 2.0);
        const QImage img = v.grab().toImage();
        QVERIFY(v.spatial());
        const QRectF side = v.sidePane(), top = v.topPane();
        QVERIFY(!side.isEmpty() && !top.isEmpty());
        QVERIFY(!side.intersects(top.adjusted(1, 1, -1, -1)));
        if (beside)
            QVERIFY(top.left() >= side.right() - 1);
        else
            QVERIFY(top.top() >= side.bottom() - 1);
        const QPointF sideTip = v.toWidget({0.175517 - 0.056009, 0.276318});
        const QPointF topTip = v.toTopView({0.175517 - 0.056009, 0.095885 + 0.102525});
        QVERIFY(side.contains(sideTip));
        QVERIFY(top.contains(topTip));
        QVERIFY2(near(pixel(img, sideTip), kAccent), qPrintable(pixel(img, sideTip).name()));
        QVERIFY2(near(pixel(img, topTip), kAccent), qPrintable(pixel(img, topTip).name()));
        // The arm's end is a white joint in the top view; the motor axis at (0, 0) is not a link tip.
        const QPointF armEnd = v.toTopView({0.175517, 0.095885});
        QVERIFY2(near(pixel(img, armEnd), Qt::white, 30), qPrintable(pixel(img, armEnd).name()));
        // Both panes hold a drawing.
        QVERIFY(accentPixels(img, side) > 100);
        QVERIFY(accentPixels(img, top) > 100);
        // Each pane has its caption; no text overlaps another or leaves the widget.
        const std::vector<QRectF> boxes = v.labelRects();
        QCOMPARE(boxes.size(), std::size_t{5});  // title, effort, time, two captions
        int inSide = 0, inTop = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            QVERIFY(QRectF(v.rect()).adjusted(-4, -2, 4, 2).contains(boxes[i]));
            inSide += side.contains(boxes[i].center()) ? 1 : 0;
            inTop += top.contains(boxes[i].center()) ? 1 : 0;
            for (std::size_t j = i + 1; j < boxes.size(); ++j) QVERIFY(!boxes[i].intersects(boxes[j]));
        }
        QCOMPARE(inSide, 1);
        QCOMPARE(inTop, 1);
    }

    void spatialTorqueIsDrawnInTheTopView()
    {
        auto p = std::make_shared<TestChainPlant>(TestChainPlant::Shape::Rotary);
        PlantView v;
        v.resize(640, 320);
        v.setPlant(p);
        v.setState(State{}, 0.0, 0.0);
        const QImage none = v.grab().toImage();
        v.setState(State{}, v.effortScale(), 0.0);
        const QImage some = v.grab().toImage();
        auto reds = [](const QImage& img, const QRectF& where) {
            int n = 0;
            const QRect r = where.toAlignedRect().intersected(img.rect());
            for (int y = r.top(); y <= r.bottom(); ++y)
                for (int x = r.left(); x <= r.right(); ++x)
                    if (near(img.pixelColor(x, y), hsmc::ui::palette::effort(), 20)) ++n;
            return n;
        };
        const QRectF top = v.topPane().adjusted(0, 40, 0, 0);  // below the caption (the effort text is above)
        QVERIFY(reds(some, top) > reds(none, top) + 50);
    }
};

QTEST_MAIN(TestPlantViewAny)
#include "tst_plantviewany.moc"
