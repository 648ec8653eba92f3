// SPDX-License-Identifier: MIT
#include "SlurmSubmit.h"

#include "OptionValues.h"

#include "SafeFile.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>

namespace hsmc::app {

namespace {

// sbatch answers at once or Slurm is unreachable: a minute is generous, and a stuck controller
// must not hang the command for ever.
constexpr int kSlurmTimeoutMs = 60'000;

struct Run {
    int code = -1;
    QString out;
    QString err;
};

Run runTool(const QString& tool, const QStringList& args)
{
    Run r;
    const QString path = QStandardPaths::findExecutable(tool);
    if (path.isEmpty()) {
        r.err = tool + " is not on PATH";
        return r;
    }
    QProcess p;
    p.start(path, args);
    if (!p.waitForStarted(kSlurmTimeoutMs) || !p.waitForFinished(kSlurmTimeoutMs)) {
        p.kill();
        p.waitForFinished(1000);
        r.err = tool + QStringLiteral(" did not answer within a minute");
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
    r.err = QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
    return r;
}

const QRegularExpression& nameRe()
{
    static const QRegularExpression re(QStringLiteral("^[A-Za-z0-9_.+-]+$"));
    return re;
}

}  // namespace

QList<QCommandLineOption> SlurmSubmit::options()
{
    return {
        {"slurm", "Write Slurm batch scripts into DIR/slurm instead of running here (see --submit)."},
        {"submit", "With --slurm: submit them with sbatch and record the job ids in DIR/slurm/jobs.json."},
        {"partition", "With --slurm: #SBATCH --partition.", "P"},
        {"time", "With --slurm: #SBATCH --time, each task's limit (minutes, HH:MM:SS or D-HH:MM:SS).", "T"},
        {"account", "With --slurm: #SBATCH --account.", "A"},
        {"qos", "With --slurm: #SBATCH --qos.", "Q"},
        {"cpus-per-task", "With --slurm: #SBATCH --cpus-per-task (1–4096); also each task's --threads (else 1).", "C"},
        {"mem", "With --slurm: #SBATCH --mem, per node (e.g. 2G).", "M"},
        {"sbatch-arg", "With --slurm: one more #SBATCH line, as written (e.g. --constraint=avx2); repeatable.", "ARG"},
    };
}

QStringList SlurmSubmit::valueOptionNames()
{
    return {"partition", "time", "account", "qos", "cpus-per-task", "mem", "sbatch-arg"};
}

bool SlurmSubmit::read(const QCommandLineParser& p, QString* error)
{
    submit_ = p.isSet("submit");
    lines_.clear();
    const auto named = [&](const char* opt) {
        if (!p.isSet(opt)) return true;
        const QString v = p.value(opt);
        if (!nameRe().match(v).hasMatch()) {
            *error = QStringLiteral("--%1: '%2' is not a Slurm name (letters, digits, _ . + -)").arg(opt, v);
            return false;
        }
        lines_ << QStringLiteral("--%1=%2").arg(opt, v);
        return true;
    };
    if (!named("partition") || !named("account") || !named("qos")) return false;
    if (p.isSet("time")) {
        // Slurm's forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, or UNLIMITED.
        static const QRegularExpression re(
            QStringLiteral("^(\\d+(:\\d{1,2}){0,2}|\\d+-\\d{1,2}(:\\d{1,2}){0,2}|UNLIMITED|INFINITE)$"));
        if (!re.match(p.value("time")).hasMatch()) {
            *error = "--time: '" + p.value("time") + "' is not a Slurm time (minutes, HH:MM:SS or D-HH:MM:SS)";
            return false;
        }
        lines_ << "--time=" + p.value("time");
    }
    if (p.isSet("cpus-per-task")) {
        if (!OptionValues::whole(p.value("cpus-per-task"), 1, 4096)) {
            *error = "--cpus-per-task: '" + p.value("cpus-per-task") + "' is not a whole number from 1 to 4096";
            return false;
        }
        lines_ << "--cpus-per-task=" + p.value("cpus-per-task");
    }
    if (p.isSet("mem")) {
        static const QRegularExpression re(QStringLiteral("^\\d+[KMGT]?$"));
        if (!re.match(p.value("mem")).hasMatch()) {
            *error = "--mem: '" + p.value("mem") + "' is not a Slurm size (a whole number, then K, M, G or T)";
            return false;
        }
        lines_ << "--mem=" + p.value("mem");
    }
    for (const QString& a : p.values("sbatch-arg")) {
        if (!a.startsWith('-') || a.contains('\n') || a.contains('\r')) {
            *error = "--sbatch-arg: '" + a + "' is not one sbatch option (it starts with '-', on one line)";
            return false;
        }
        lines_ << a;
    }
    return true;
}

QString SlurmSubmit::header(const QString& jobName, const QString& outputPattern, const QString& arraySpec) const
{
    QString h = QStringLiteral("#SBATCH --job-name=%1\n#SBATCH --output=%2\n").arg(jobName, outputPattern);
    if (!arraySpec.isEmpty()) h += "#SBATCH --array=" + arraySpec + '\n';
    for (const QString& l : lines_) h += "#SBATCH " + l + '\n';
    return h + '\n';
}

QString SlurmSubmit::sbatchPath(QString* error)
{
    const QString path = QStandardPaths::findExecutable(QStringLiteral("sbatch"));
    if (path.isEmpty())
        *error = QStringLiteral(
            "sbatch is not on PATH: --submit needs a Slurm login node (without --submit the "
            "scripts are only written)");
    return path;
}

std::optional<QString> SlurmSubmit::sbatch(const QString& script, const QStringList& afterAny, QString* error)
{
    QStringList args{QStringLiteral("--parsable")};
    if (!afterAny.isEmpty()) args << "--dependency=afterany:" + afterAny.join(':');
    args << script;
    const Run r = runTool(QStringLiteral("sbatch"), args);
    // --parsable prints "ID" or "ID;CLUSTER".
    const QString id = r.out.trimmed().section(';', 0, 0);
    static const QRegularExpression digits(QStringLiteral("^\\d+$"));
    if (r.code != 0 || !digits.match(id).hasMatch()) {
        *error = QStringLiteral("sbatch %1 failed: %2").arg(script, r.err.isEmpty() ? r.out.trimmed() : r.err);
        return std::nullopt;
    }
    return id;
}

std::set<int> SlurmSubmit::activeTasks(const QString& arrayId)
{
    // -r: one line per array task; %K: its index. Finished tasks are not in these states.
    const Run r = runTool(
        QStringLiteral("squeue"),
        {"-h", "-r", "-j", arrayId, "-t", "PENDING,RUNNING,CONFIGURING,COMPLETING,SUSPENDED,REQUEUED", "-o", "%K"});
    std::set<int> tasks;
    if (r.code != 0) return tasks;
    for (const QString& line : r.out.split('\n', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int k = line.trimmed().toInt(&ok);
        if (ok) tasks.insert(k);
    }
    return tasks;
}

QString SlurmSubmit::jobState(const QString& id)
{
    const Run r = runTool(QStringLiteral("squeue"), {"-h", "-j", id, "-t", "all", "-o", "%T"});
    return r.code == 0 ? r.out.section('\n', 0, 0).trimmed() : QString();
}

bool SlurmSubmit::cancel(const QString& id, QString* error)
{
    const Run r = runTool(QStringLiteral("scancel"), {id});
    if (r.code == 0) return true;
    *error = QStringLiteral("scancel %1 failed: %2").arg(id, r.err);
    return false;
}

QString SlurmSubmit::arraySpec(const std::set<int>& tasks)
{
    QStringList parts;
    for (auto it = tasks.begin(); it != tasks.end();) {
        const int first = *it;
        int last = first;
        for (++it; it != tasks.end() && *it == last + 1; ++it) last = *it;
        parts << (last == first ? QString::number(first) : QStringLiteral("%1-%2").arg(first).arg(last));
    }
    return parts.join(',');
}

QString SlurmSubmit::shellQuote(const QString& s)
{
    QString q = s;
    q.replace('\'', QStringLiteral("'\\''"));
    return '\'' + q + '\'';
}

QJsonObject SlurmSubmit::readJobs(const QString& path, QString* error)
{
    QFile f(path);
    if (!f.exists()) return {};
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot read %1: %2").arg(path, f.errorString());
        return {};
    }
    QJsonParseError pe;
    const QJsonDocument d = QJsonDocument::fromJson(f.read(1 << 20), &pe);
    if (!d.isObject())
        *error = QStringLiteral("%1 is not a jobs record (%2); remove it to start over").arg(path, pe.errorString());
    return d.object();
}

bool SlurmSubmit::writeJobs(const QString& path, const QJsonObject& jobs, QString* error)
{
    return io::writeFileAtomically(path, QJsonDocument(jobs).toJson(QJsonDocument::Indented), error);
}

}  // namespace hsmc::app
