// SPDX-License-Identifier: MIT
#pragma once
// Talking to Slurm for `hsmc-cli study --slurm` and `hsmc-cli tune --slurm`: the #SBATCH options
// every job shares, the batch scripts' text, and sbatch / squeue / scancel run through QProcess
// (found on PATH, as a user on a login node would run them). Nothing here schedules anything:
// Slurm does; this writes scripts, submits them and records the job ids.
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <set>

namespace hsmc::app {

class SlurmSubmit {
public:
    /// The options shared by the study and the tuning forms (--slurm, --submit and the #SBATCH ones).
    static QList<QCommandLineOption> options();
    /// Names of those options that take a value, so a pass-through parser can skip their values.
    static QStringList valueOptionNames();

    /// Reads the shared options from a parser that has them; false with a message on bad values.
    bool read(const QCommandLineParser& p, QString* error);
    bool submit() const { return submit_; }

    /// "#SBATCH --job-name=…" and the user's options, one line each, then a blank line.
    QString header(const QString& jobName, const QString& outputPattern, const QString& arraySpec) const;

    /// Where sbatch lives; empty (with a message) when it is not on PATH.
    static QString sbatchPath(QString* error);
    /// sbatch --parsable [--dependency=afterany:IDS] SCRIPT; the job id, or nothing with a message.
    static std::optional<QString> sbatch(const QString& script, const QStringList& afterAny, QString* error);
    /// The array task ids of job ARRAY that are still pending or running (squeue); empty when none.
    static std::set<int> activeTasks(const QString& arrayId);
    /// Slurm's state of a job (PENDING, RUNNING…), or empty when squeue no longer knows it.
    static QString jobState(const QString& id);
    static bool cancel(const QString& id, QString* error);

    /// 0-3,5,7-8 from a sorted set: the --array syntax.
    static QString arraySpec(const std::set<int>& tasks);
    /// A word for bash, in single quotes.
    static QString shellQuote(const QString& s);

    /// DIR/slurm/jobs.json: read (empty when absent) and written atomically.
    static QJsonObject readJobs(const QString& path, QString* error);
    static bool writeJobs(const QString& path, const QJsonObject& jobs, QString* error);

private:
    bool submit_ = false;
    QStringList lines_;  // the #SBATCH options, without the prefix
};

}  // namespace hsmc::app
