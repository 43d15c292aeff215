// exotendon: the command-line program. It parses options and wires the library's layers
// together; it holds no physics. Each subcommand lives in its own <Name>Command.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "Commands.h"
#include "Version.h"
#include "exotendon/batch/Manifest.h"
#include "exotendon/io/SignalCleanup.h"

int main(int argc, char** argv) {
    using namespace exotendon;
    // SIGINT, SIGTERM, SIGHUP: remove the unfinished output folder, exit 128 + the signal.
    SignalCleanup::install();
    CLI::App app{
        "exotendon: ankle plantarflexors with an elastic ankle exoskeleton (Sawicki & Khan 2016 "
        "model)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", app::versionText,
                         "print the version, the git commit it was built from and the versions "
                         "of Simbody, SUNDIALS and Eigen it was built with, and exit");
    app::Context context;
    context.argv0 = argc > 0 ? argv[0] : "";
    context.command = "exotendon";
    // as a shell would read it back: words with spaces or quotes are quoted (shellWord)
    for (int i = 1; i < argc; ++i) context.command += " " + shellWord(argv[i]);
    for (int i = 1; i < argc; ++i) context.args.emplace_back(argv[i]);

    const std::vector<app::Command> commands = {
        app::addInfoCommand(app, context),      app::addSweepCommand(app, context),
        app::addPlotCommand(app, context),      app::addForwardCommand(app, context),
        app::addCalibrateCommand(app, context), app::addBatchCommand(app, context),
        app::addMergeCommand(app, context),     app::addUncertaintyCommand(app, context),
        app::addDesignCommand(app, context),    app::addValidateCommand(app, context)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every command-line error is bad input (2), as documented,
        // on one "error:" line like every other error.
        if (e.get_exit_code() == 0) return app.exit(e);
        std::cerr << "error: " << e.what() << " (run with --help for the options)\n";
        return 2;
    }
    app::setStage("reading the model and inputs");
    try {
        for (const app::Command& c : commands)
            if (c.cli->parsed()) return c.run();
    } catch (const SettingError& e) {
        std::cerr << "error: " << e.render(app::optionName) << "\n";
        return 2;
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const ParameterError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 3;
    } catch (const NumericalError& e) {
        // what failed and where (time, state) come from the thrower; from which input, here
        std::cerr << "error: numerical failure: " << e.what() << " (while " << app::stage()
                  << ")\n";
        return 4;
    } catch (const ConcurrentWriteError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    } catch (const std::length_error&) {  // a vector asked for more than it can hold
        std::cerr << "error: out of memory while " << app::stage()
                  << " (a size beyond any limit)\n";
        return 4;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory while " << app::stage()
                  << " (see --max-memory and the memory budget in docs/robustness.md)\n";
        return 4;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
