// SPDX-License-Identifier: MIT
#include "SlurmCommands.h"

#include "CliCommands.h"  // exit codes
#include "Console.h"
#include "OptionValues.h"
#include "SlurmSubmit.h"

#include "SafeFile.h"
#include "StudyFile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>

namespace hsmc::app {

namespace {

int fail(int code, const QString& command, const QString& m)
{
    Console::err("hsmc-cli " + command + ": " + m + '\n');
    return code;
}

// What one --slurm command hands to Slurm: N tasks, the ones still to run, and the two scripts.
struct Plan {
    QString command;  // "study" or "tune"
    QString dir;      // absolute
    int count = 0;
    std::set<int> missing;
    QString taskBody;      // the array task's commands, after the #SBATCH lines
    QString mergeBody;     // the merge job's
    QString mergedMarker;  // a file the merge leaves: when present and nothing is missing, all is done
};

QString self()
{
    return QCoreApplication::applicationFilePath();
}

QString script(const SlurmSubmit& slurm, const QString& what, const QString& name, const QString& output,
               const QString& array, const QString& body)
{
    return QStringLiteral("#!/bin/bash\n# Written by hsmc-cli: %1.\n").arg(what) + slurm.header(name, output, array) +
           "set -eu\n" + body;
}

int carryOut(const Plan& plan, const SlurmSubmit& slurm)
{
    QString error;
    // Refused before anything is written: no half-made submission to clean up.
    if (slurm.submit() && SlurmSubmit::sbatchPath(&error).isEmpty()) return fail(kExitUsage, plan.command, error);
    const QDir slurmDir(QDir(plan.dir).filePath(QStringLiteral("slurm")));
    if (!QDir().mkpath(slurmDir.path()))
        return fail(kExitIo, plan.command, QStringLiteral("cannot create the folder %1").arg(slurmDir.path()));
    const QString jobsPath = slurmDir.filePath(QStringLiteral("jobs.json"));
    QJsonObject jobs = SlurmSubmit::readJobs(jobsPath, &error);
    if (!error.isEmpty()) return fail(kExitUsage, plan.command, error);
    if (jobs.contains("tasks") && jobs.value("tasks").toInt() != plan.count)
        return fail(kExitUsage, plan.command,
                    QStringLiteral("%1 was split into %2 tasks, not %3: use the same count or another --out folder")
                        .arg(plan.dir)
                        .arg(jobs.value("tasks").toInt())
                        .arg(plan.count));
    QJsonArray submissions = jobs.value("submissions").toArray();

    // Tasks of earlier arrays still queued or running will produce their files: not resubmitted,
    // and the new merge waits for them too.
    std::set<int> todo = plan.missing;
    QStringList waitFor;
    if (slurm.submit())
        for (const auto& s : submissions) {
            const QString array = s.toObject().value("array").toString();
            if (array.isEmpty()) continue;
            const std::set<int> active = SlurmSubmit::activeTasks(array);
            if (active.empty()) continue;
            waitFor << array;
            for (const int k : active) todo.erase(k);
        }

    const QString shards = slurmDir.filePath(QStringLiteral("shards.sbatch"));
    const QString merge = slurmDir.filePath(QStringLiteral("merge.sbatch"));
    const QString arraySpec = SlurmSubmit::arraySpec(todo);
    const QString logs = slurmDir.path() + '/';
    if (!todo.empty() &&
        !io::writeFileAtomically(
            shards,
            script(slurm, QStringLiteral("one %1 task per array task").arg(plan.command),
                   "hsmc-" + plan.command + "-tasks", logs + "task-%a-job%A.out", arraySpec, plan.taskBody)
                .toUtf8(),
            &error))
        return fail(kExitIo, plan.command, error);
    if (!io::writeFileAtomically(merge,
                                 script(slurm, QStringLiteral("the %1's merge, after every task").arg(plan.command),
                                        "hsmc-" + plan.command + "-merge", logs + "merge-job%j.out", {}, plan.mergeBody)
                                     .toUtf8(),
                                 &error))
        return fail(kExitIo, plan.command, error);

    if (!slurm.submit()) {
        QString text = todo.empty() ? QStringLiteral("nothing left to compute; wrote %1\n").arg(merge)
                                    : QStringLiteral(
                                          "wrote %1 (array %2 of %3) and %4; submit them with\n"
                                          "  id=$(sbatch --parsable %1)\n"
                                          "  sbatch --dependency=afterany:$id %4\n")
                                          .arg(shards, arraySpec)
                                          .arg(plan.count)
                                          .arg(merge);
        return Console::out(text) ? kExitOk : kExitIo;
    }

    if (plan.missing.empty() && QFileInfo::exists(QDir(plan.dir).filePath(plan.mergedMarker)))
        return Console::out(QStringLiteral("nothing to do: all %1 tasks are done and merged in %2\n")
                                .arg(plan.count)
                                .arg(plan.dir))
                   ? kExitOk
                   : kExitIo;

    // A merge still pending from before would run on what it finds then: replaced by the new one.
    if (!submissions.isEmpty()) {
        const QString old = submissions.last().toObject().value("merge").toString();
        if (!old.isEmpty() && SlurmSubmit::jobState(old) == QLatin1String("PENDING")) {
            if (!SlurmSubmit::cancel(old, &error)) return fail(kExitIo, plan.command, error);
            Console::out(QStringLiteral("cancelled the stale merge job %1\n").arg(old));
        }
    }

    QJsonObject record{{"submitted", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    if (!todo.empty()) {
        const auto id = SlurmSubmit::sbatch(shards, {}, &error);
        if (!id) return fail(kExitIo, plan.command, error);
        record.insert("array", *id);
        record.insert("array_tasks", arraySpec);
        waitFor.prepend(*id);
    }
    const auto mergeId = SlurmSubmit::sbatch(merge, waitFor, &error);
    if (mergeId) record.insert("merge", *mergeId);
    submissions.append(record);
    jobs.insert("command", plan.command);
    jobs.insert("out", plan.dir);
    jobs.insert("tasks", plan.count);
    jobs.insert("submissions", submissions);
    QString writeError;
    if (!SlurmSubmit::writeJobs(jobsPath, jobs, &writeError)) return fail(kExitIo, plan.command, writeError);
    if (!mergeId) return fail(kExitIo, plan.command, error);

    QString text;
    if (record.contains("array"))
        text += QStringLiteral("tasks: job array %1 (tasks %2 of 0-%3)\n")
                    .arg(record.value("array").toString(), arraySpec)
                    .arg(plan.count - 1);
    text += QStringLiteral("merge: job %1 (after %2, whatever their outcome)\n")
                .arg(*mergeId, waitFor.isEmpty() ? QStringLiteral("nothing") : waitFor.join(", "));
    text += QStringLiteral("job ids recorded in %1; logs in %2\n").arg(jobsPath, slurmDir.path());
    return Console::out(text) ? kExitOk : kExitIo;
}

// What a child hsmc-cli said on standard error, without Qt's notes on the environment.
QString childMessage(QProcess& p)
{
    QStringList lines = QString::fromLocal8Bit(p.readAllStandardError()).split('\n', Qt::SkipEmptyParts);
    lines.removeIf([](const QString& l) { return l.startsWith(QLatin1String("QStandardPaths:")); });
    return lines.join('\n');
}

QStringList quoted(const QStringList& words)
{
    QStringList q;
    for (const QString& w : words) q << SlurmSubmit::shellQuote(w);
    return q;
}

// Which shards DIR still lacks, as `hsmc-cli study STUDY --missing-shards N --out DIR` says.
std::optional<std::set<int>> missingShards(const QString& spec, int n, const QString& dir, QString* error)
{
    std::set<int> all;
    for (int k = 0; k < n; ++k) all.insert(k);
    if (!QFileInfo::exists(QDir(dir).filePath(QStringLiteral("shards")))) return all;
    QProcess p;
    p.start(self(), {"study", spec, "--missing-shards", QString::number(n), "--out", dir});
    if (!p.waitForFinished(120'000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        *error = "cannot tell which shards are missing: " + childMessage(p);
        return std::nullopt;
    }
    std::set<int> missing;
    for (const QString& w : QString::fromUtf8(p.readAllStandardOutput()).trimmed().split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int k = w.trimmed().toInt(&ok);
        if (!ok || k < 0 || k >= n) {
            *error = "unexpected answer from --missing-shards: '" + w + "'";
            return std::nullopt;
        }
        missing.insert(k);
    }
    return missing;
}

}  // namespace

bool wantsSlurm(const QStringList& args)
{
    return args.contains(QLatin1String("--slurm"));
}

int cmdStudySlurm(const QStringList& args)
{
    const QString cmd = QStringLiteral("study");
    QCommandLineParser p;
    p.setApplicationDescription(
        "Run a study as a Slurm job array: writes DIR/slurm/shards.sbatch (task K of N runs\n"
        "'hsmc-cli study STUDY --shard K/N --out DIR') and DIR/slurm/merge.sbatch ('hsmc-cli study merge\n"
        "DIR --out DIR', after every task whatever happened: it names missing shards and exits non-zero\n"
        "rather than merge part of a study). With --submit: sbatch both, print the job ids, record them in\n"
        "DIR/slurm/jobs.json. The same command again submits only the shards still missing (not those\n"
        "still queued or running) and cancels a merge still pending from before. Task and merge logs:\n"
        "DIR/slurm/*.out. DIR and this program must be on a filesystem every node sees.");
    p.addHelpOption();
    p.addPositionalArgument("STUDY", "The study file.");
    const QCommandLineOption out{"out", "Output folder, on a filesystem every node sees.", "DIR"};
    const QCommandLineOption arraySize{"array-size", "Shards: array tasks (default 16).", "N", "16"};
    const QCommandLineOption threads{"threads", "Each task's worker threads.", "N"};
    const QCommandLineOption metric{"metric", "The merge's map metric.", "ID"};
    p.addOptions({out, arraySize, threads, metric});
    p.addOptions(SlurmSubmit::options());
    if (!p.parse(QStringList{"hsmc-cli study"} + args))
        return fail(kExitUsage, cmd,
                    p.errorText() +
                        " (with --slurm: STUDY, --out, --array-size, --threads, --metric and the "
                        "#SBATCH options)");
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (p.positionalArguments().size() != 1) return fail(kExitUsage, cmd, "--slurm needs exactly one study file");
    if (!p.isSet(out) || p.value(out).isEmpty()) return fail(kExitUsage, cmd, "--out DIR is required");
    SlurmSubmit slurm;
    QString error;
    if (!slurm.read(p, &error)) return fail(kExitUsage, cmd, error);

    QString spec = p.positionalArguments().first();
    const auto loaded = io::loadStudy(spec);
    if (!loaded.study) return fail(kExitUsage, cmd, loaded.error + QStringLiteral(" (nothing written)"));
    if (!spec.startsWith(QLatin1String(":/"))) spec = QFileInfo(spec).absoluteFilePath();
    const auto cells = static_cast<long long>(core::cellCount(loaded.study->spec));
    const auto n = OptionValues::whole(p.value(arraySize), 1, std::min<long long>(cells, 100'000));
    if (!n)
        return fail(kExitUsage, cmd,
                    QStringLiteral("--array-size: '%1' is not a whole number from 1 to %2 (the study has %3 cells)")
                        .arg(p.value(arraySize))
                        .arg(std::min<long long>(cells, 100'000))
                        .arg(cells));
    // Without --threads a task uses the CPUs Slurm granted it (one unless --cpus-per-task), not the node's.
    QString threadArgs = QStringLiteral("--threads \"${SLURM_CPUS_PER_TASK:-1}\" ");
    if (p.isSet(threads)) {
        if (!OptionValues::whole(p.value(threads), 1, 256))
            return fail(kExitUsage, cmd, "--threads: '" + p.value(threads) + "' is not a whole number from 1 to 256");
        threadArgs = "--threads " + p.value(threads) + ' ';
    }

    Plan plan;
    plan.command = cmd;
    plan.dir = QDir(p.value(out)).absolutePath();
    plan.count = static_cast<int>(*n);
    const auto missing = missingShards(spec, plan.count, plan.dir, &error);
    if (!missing) return fail(kExitIo, cmd, error);
    plan.missing = *missing;
    const QString hsmc = SlurmSubmit::shellQuote(self());
    const QString dir = SlurmSubmit::shellQuote(plan.dir);
    plan.taskBody = QStringLiteral("exec %1 study %2 --shard \"$SLURM_ARRAY_TASK_ID/%3\" %4--out %5\n")
                        .arg(hsmc, SlurmSubmit::shellQuote(spec))
                        .arg(plan.count)
                        .arg(threadArgs, dir);
    const QString metricArg =
        p.isSet(metric) ? "--metric " + SlurmSubmit::shellQuote(p.value(metric)) + ' ' : QString();
    plan.mergeBody = QStringLiteral("exec %1 study merge %2 %3--out %2\n").arg(hsmc, dir, metricArg);
    plan.mergedMarker = QStringLiteral("runs.csv");
    return carryOut(plan, slurm);
}

int cmdTuneSlurm(const QStringList& args)
{
    const QString cmd = QStringLiteral("tune");
    // The tuning's own options go through to every task as given; these are taken out.
    QStringList mine{"hsmc-cli tune"};
    QStringList passed;
    QString out;
    QString restarts;
    QString seed = QStringLiteral("1");
    bool hasThreads = false;
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        QCommandLineParser help;
        help.addOptions(SlurmSubmit::options());
        help.addOption({"restarts", "With --slurm: the array's tasks, one tuning each (1–10000).", "R"});
        const QString options = help.helpText();
        return Console::out(
                   "Usage: hsmc-cli tune [tuning options] --slurm --restarts R [options] [--submit] --out DIR\n\n"
                   "Independent restarts of a tuning as a Slurm job array: task K runs 'hsmc-cli tune' with the\n"
                   "tuning options given, --seed S+K (S: --seed, default 1) and --out DIR/restarts/K, from the\n"
                   "folder this was run in; the merge job, after every task whatever happened, runs 'hsmc-cli tune\n"
                   "merge DIR/restarts/* --out DIR' (the best restart and the non-dominated union of the fronts).\n"
                   "Scripts, logs and jobs.json in DIR/slurm; the same command again submits only the restarts\n"
                   "without tuned.json. DIR and this program must be on a filesystem every node sees.\n\n" +
                   options.mid(std::max<qsizetype>(0, options.indexOf("Options:"))))
                   ? kExitOk
                   : kExitIo;
    }
    const QStringList valued = SlurmSubmit::valueOptionNames() + QStringList{"restarts", "seed", "out"};
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        QString name = a;
        while (name.startsWith('-')) name.remove(0, 1);
        const QString key = name.section('=', 0, 0);
        if (!a.startsWith('-') || (!valued.contains(key) && key != "slurm" && key != "submit")) {
            hasThreads = hasThreads || key == QLatin1String("threads");
            passed << a;
            continue;
        }
        QString value;
        if (valued.contains(key)) {
            if (name.contains('='))
                value = name.section('=', 1);
            else if (i + 1 < args.size())
                value = args[++i];
            else
                return fail(kExitUsage, cmd, "--" + key + " needs a value");
        }
        if (key == "out")
            out = value;
        else if (key == "restarts")
            restarts = value;
        else if (key == "seed")
            seed = value;
        else
            mine << "--" + key << (valued.contains(key) ? QStringList{value} : QStringList{});
    }
    QCommandLineParser p;
    p.addOptions(SlurmSubmit::options());
    if (!p.parse(mine)) return fail(kExitUsage, cmd, p.errorText());
    SlurmSubmit slurm;
    QString error;
    if (!slurm.read(p, &error)) return fail(kExitUsage, cmd, error);
    if (out.isEmpty()) return fail(kExitUsage, cmd, "--out DIR is required");
    const auto r = OptionValues::whole(restarts, 1, 10'000);
    if (!r)
        return fail(kExitUsage, cmd,
                    restarts.isEmpty() ? QStringLiteral("--slurm needs --restarts R (the array's tasks)")
                                       : "--restarts: '" + restarts + "' is not a whole number from 1 to 10000");
    const auto s = OptionValues::unsignedWhole(seed);
    if (!s) return fail(kExitUsage, cmd, "--seed: '" + seed + "' is not a whole number ≥ 0");

    // The tuning's options checked here, not in every task: its parser stops at --help once they parse.
    QProcess check;
    check.start(self(), QStringList{"tune"} + passed + QStringList{"--seed", seed, "--out", out, "--help"});
    if (!check.waitForFinished(60'000) || check.exitStatus() != QProcess::NormalExit || check.exitCode() != 0) {
        const QString m = childMessage(check);
        if (m.isEmpty()) return fail(kExitUsage, cmd, QStringLiteral("the tuning options could not be checked"));
        Console::err(m + '\n');
        return kExitUsage;
    }

    Plan plan;
    plan.command = cmd;
    plan.dir = QDir(out).absolutePath();
    plan.count = static_cast<int>(*r);
    for (int k = 0; k < plan.count; ++k)
        if (!QFileInfo::exists(QDir(plan.dir).filePath(QStringLiteral("restarts/%1/tuned.json").arg(k))))
            plan.missing.insert(k);
    const QString hsmc = SlurmSubmit::shellQuote(self());
    const QString dir = SlurmSubmit::shellQuote(plan.dir);
    // Restart K: seed S + K, into DIR/restarts/K; relative paths as from where this was submitted.
    plan.taskBody = QStringLiteral(
                        "cd %1\nexec %2 tune %3 --seed \"$((%4 + SLURM_ARRAY_TASK_ID))\" --out "
                        "%5/restarts/\"$SLURM_ARRAY_TASK_ID\"\n")
                        .arg(SlurmSubmit::shellQuote(QDir::currentPath()), hsmc,
                             quoted(passed).join(' ') +
                                 (hasThreads ? QString() : QStringLiteral(" --threads \"${SLURM_CPUS_PER_TASK:-1}\"")))
                        .arg(*s)
                        .arg(dir);
    plan.mergeBody = QStringLiteral("exec %1 tune merge %2/restarts/* --out %2\n").arg(hsmc, dir);
    plan.mergedMarker = QStringLiteral("tuned.json");
    return carryOut(plan, slurm);
}

}  // namespace hsmc::app
