#include <QtTest>
class TestStub : public QObject { Q_OBJECT };
QTEST_MAIN(TestStub)
#include "tst_helpbrowser.moc"
