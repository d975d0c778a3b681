// motiondex-cli: the section-6 evaluation, queries, benchmarks and file info
// from the command line. Each subcommand lives in its own file.
#include "cli_common.h"

#include <QCoreApplication>
#include <QTextStream>

using namespace motiondex::cli;

static void printUsage(QTextStream &stream)
{
    stream << "Usage: motiondex-cli <command> [options]\n\n"
              "Commands:\n"
              "  eval DIR     the paper's section-6 experiment on every take under DIR\n"
              "  query TAKE LIBRARY_DIR   top-k Psi matches of TAKE with the per-level trace\n"
              "  bench        search, insertion, feature and top-k timings on real and synthetic libraries\n"
              "  info FILE    format, frames, rate and channels of a take file\n"
              "  library ACTION FILE ...   create, import into, list, query, remove, relabel, check or configure a "
              "library\n\n"
              "'motiondex-cli <command> --help' describes a command's options.\n";
}

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("motiondex-cli");
    QCoreApplication::setOrganizationName("MotionDex");
    QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2 || arguments[1] == "--help" || arguments[1] == "-h") {
        printUsage(out());
        return arguments.size() < 2 ? 2 : 0;
    }
    const QString command = arguments.takeAt(1);
    if (command == "eval")
        return runEval(arguments);
    if (command == "query")
        return runQuery(arguments);
    if (command == "bench")
        return runBench(arguments);
    if (command == "info")
        return runInfo(arguments);
    if (command == "library")
        return runLibrary(arguments);
    err() << "error: unknown command '" << command << "'\n\n";
    printUsage(err());
    return 2;
}
