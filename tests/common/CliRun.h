// SPDX-License-Identifier: MIT
#pragma once
// The product's executables run by the tests through QProcess: exit code and both outputs.
// runProgram runs any of them; runCli is hsmc-cli, HSMC_CLI_PATH (set by the test's
// CMakeLists.txt). The child gets the offscreen platform (reproduce and the lab's --export draw)
// and timeoutMs to finish; -1 means it did not finish in time, -2 that it crashed.
#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace hsmc::test {

struct CliResult {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

inline CliResult runProgram(const QString& program, const QStringList& args, int timeoutMs = 120'000)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(program, args);
    CliResult r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

#ifdef HSMC_CLI_PATH
inline CliResult runCli(const QStringList& args, int timeoutMs = 120'000)
{
    return runProgram(QStringLiteral(HSMC_CLI_PATH), args, timeoutMs);
}
#endif

}  // namespace hsmc::test
