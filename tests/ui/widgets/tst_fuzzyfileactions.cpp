// SPDX-License-Identifier: MIT
// FuzzyFileActions, the fuzzy editor's Export… / Import…: the real buttons, with the file dialog
// and the warning replaced. An export imported into another editor gives it the same sets,
// centres, k1 and S_scale bit for bit and emits the edit signals a drag emits; a file with
// another structure is refused with the line and what differs, and nothing changes; a new
// S_scale nobody routes to the simulation is not shown as if it were in effect.
#include "FuzzyEditor.h"
#include "FuzzyFileActions.h"
#include "control/FuzzyGain.h"

#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <bit>
#include <cstdint>

using hsmc::core::FuzzyParams;
using hsmc::ui::FuzzyEditor;
using hsmc::ui::FuzzyFileActions;

Q_DECLARE_METATYPE(hsmc::core::FuzzyParams)

namespace {
FuzzyParams edited()
{
    FuzzyParams f;
    f.peaks = {-1.2, -0.8, -0.25, 0.1, 0.3, 0.75, 1.1};
    f.centres = {1.3, 0.9, 0.2, 0.05, 0.4, 0.6, 1.5};
    f.k1 = 2.5;
    return f;
}

bool same(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same(const FuzzyParams& a, const FuzzyParams& b)
{
    bool ok = same(a.k1, b.k1);
    for (int j = 0; j < hsmc::core::kFuzzySets; ++j)
        ok = ok && same(a.peaks[j], b.peaks[j]) && same(a.centres[j], b.centres[j]);
    return ok;
}

// Replaces the dialogs: the file prompt answers `path`, warnings are collected.
void answer(FuzzyFileActions* a, const QString& path, QStringList* warnings)
{
    a->prompts().file = [path](const QString&, const QString&, bool, const QString&) { return path; };
    a->prompts().warn = [warnings](const QString&, const QString& text) { warnings->append(text); };
}
}  // namespace

class TestFuzzyFileActions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<FuzzyParams>(); }
    void exportThenImport_data();
    void exportThenImport();
    void refusedFileChangesNothing();
    void unroutedScaleIsNotTaken();
    void exportNeedsAKnownSuffix();
    void exportFailureIsShown();
};

void TestFuzzyFileActions::exportThenImport_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("fis") << QStringLiteral("gain.fis");
    QTest::newRow("fll") << QStringLiteral("gain.fll");
}

void TestFuzzyFileActions::exportThenImport()
{
    QFETCH(QString, name);
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    QStringList warnings;

    FuzzyEditor source;
    source.setParams(edited(), 0.37);
    source.show();
    auto* out = source.fileActions();
    QVERIFY(out);
    QVERIFY(out->exportButton()->isVisible());
    answer(out, path, &warnings);
    QTest::mouseClick(out->exportButton(), Qt::LeftButton);
    QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
    QVERIFY(QFile::exists(path));
    QVERIFY(out->note().contains(name));

    FuzzyEditor target;
    target.show();
    QSignalSpy edits(&target, &FuzzyEditor::paramsEdited);
    QSignalSpy scales(&target, &FuzzyEditor::scaleEdited);
    auto* in = target.fileActions();
    answer(in, path, &warnings);
    QTest::mouseClick(in->importButton(), Qt::LeftButton);
    QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
    QCOMPARE(edits.count(), 1);
    QVERIFY(same(edits.first().first().value<FuzzyParams>(), edited()));
    QCOMPARE(scales.count(), 1);
    QVERIFY(same(scales.first().first().toDouble(), 0.37));
    QVERIFY(same(target.params(), edited()));
    QVERIFY(same(target.sScale(), 0.37));
    // What the editor draws is the imported gain: on the right shoulder eta = k1·y7 = 2.5·1.5.
    const QPolygonF curve = target.switchingSamples();
    QVERIFY(!curve.isEmpty());
    QCOMPARE(curve.last().y(), 3.75);
}

void TestFuzzyFileActions::refusedFileChangesNothing()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("five.fll"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "Engine: five\n"
        "InputVariable: Sn\n"
        "  range: -1 1\n"
        "  term: A Trapezoid -inf -inf -1 -0.5\n"
        "  term: B Triangle -1 -0.5 0\n"
        "  term: C Triangle -0.5 0 0.5\n"
        "  term: D Triangle 0 0.5 1\n"
        "  term: E Trapezoid 0.5 1 inf inf\n"
        "OutputVariable: eta\n"
        "  range: 0 1\n"
        "  defuzzifier: WeightedAverage\n"
        "  term: A Constant 1\n  term: B Constant 0.5\n  term: C Constant 0\n"
        "  term: D Constant 0.5\n  term: E Constant 1\n"
        "RuleBlock: rules\n"
        "  rule: if Sn is A then eta is A\n  rule: if Sn is B then eta is B\n"
        "  rule: if Sn is C then eta is C\n  rule: if Sn is D then eta is D\n"
        "  rule: if Sn is E then eta is E\n");
    f.close();
    FuzzyEditor editor;
    editor.setParams(edited(), 0.37);
    QSignalSpy edits(&editor, &FuzzyEditor::paramsEdited);
    QStringList warnings;
    answer(editor.fileActions(), path, &warnings);
    QTest::mouseClick(editor.fileActions()->importButton(), Qt::LeftButton);
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings.first().endsWith(
                 QStringLiteral("five.fll: line 2: input 'Sn' has 5 membership functions, the lab's fuzzy gain has 7")),
             qPrintable(warnings.first()));
    QCOMPARE(edits.count(), 0);
    QVERIFY(same(editor.params(), edited()));
    QVERIFY(same(editor.sScale(), 0.37));
}

void TestFuzzyFileActions::unroutedScaleIsNotTaken()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("paper-like.fis"));
    FuzzyEditor source;
    FuzzyParams f;
    f.k1 = 5.0;
    source.setParams(f, 0.001);
    QStringList warnings;
    answer(source.fileActions(), path, &warnings);
    QVERIFY(source.fileActions()->exportTo(path));

    FuzzyEditor target;  // nobody listens to scaleEdited
    QSignalSpy edits(&target, &FuzzyEditor::paramsEdited);
    QVERIFY(target.fileActions()->importFrom(path));
    QCOMPARE(edits.count(), 1);
    QCOMPARE(target.params().k1, 5.0);
    QCOMPARE(target.sScale(), 1.0);
    QVERIFY2(target.fileActions()->note().contains(QStringLiteral("not its S_scale = 0.001")),
             qPrintable(target.fileActions()->note()));
}

void TestFuzzyFileActions::exportNeedsAKnownSuffix()
{
    QTemporaryDir dir;
    FuzzyEditor editor;
    QStringList warnings;
    answer(editor.fileActions(), dir.filePath(QStringLiteral("gain.txt")), &warnings);
    QTest::mouseClick(editor.fileActions()->exportButton(), Qt::LeftButton);
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings.first().contains(QStringLiteral("name the file .fis (MATLAB) or .fll (fuzzylite)")),
             qPrintable(warnings.first()));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("gain.txt"))));
}

void TestFuzzyFileActions::exportFailureIsShown()
{
    QTemporaryDir dir;
    const QString plain = dir.filePath(QStringLiteral("plain"));
    QFile f(plain);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    FuzzyEditor editor;
    QStringList warnings;
    const QString path = plain + QStringLiteral("/gain.fis");  // under a file: cannot be created
    answer(editor.fileActions(), path, &warnings);
    QVERIFY(!editor.fileActions()->exportTo(path));
    QCOMPARE(warnings.size(), 1);
    QVERIFY2(warnings.first().contains(path), qPrintable(warnings.first()));
}

QTEST_MAIN(TestFuzzyFileActions)
#include "tst_fuzzyfileactions.moc"
