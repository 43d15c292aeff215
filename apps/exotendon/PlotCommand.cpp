// exotendon plot DIR: (re)make the figures of an output folder (the script its kind has).
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/io/Resources.h"
#include "exotendon/report/Plot.h"

namespace exotendon::app {

std::string plotMessage(const PlotOutcome& outcome) {
    const std::string text = renderParameterNames(outcome.message, optionName);
    return outcome.ok ? text : "exotendon plot: " + text;
}

bool reportPlots(const std::string& outDir, const Context& context, bool svg) {
    std::cout << "making figures (matplotlib) ...\n" << std::flush;
    PlotOutcome outcome;
    std::string message;
    try {
        outcome = makePlots(outDir, findResource(plotScriptOf(outDir), context.argv0),
                            kDefaultPython, svg);
        message = plotMessage(outcome);
    } catch (const InputError& e) {  // the plot script is not installed
        message = e.what();
    }
    (outcome.ok ? std::cout : std::cerr) << (outcome.ok ? "" : "warning: ") << message << "\n";
    return outcome.ok;
}

void addSvgFlag(CLI::App* cli, bool& svg) {
    cli->add_flag("--svg", svg,
                  "also write the figures as SVG (figures/*.svg, for editing); default: PNG only");
}

Command addPlotCommand(CLI::App& app, const Context& context) {
    auto dir = std::make_shared<std::string>();
    auto svg = std::make_shared<bool>(false);
    CLI::App* cli = app.add_subcommand(
        "plot",
        "(re)make the figures of an output folder: sweep and forward (with report.html), design, "
        "calibrate, uncertainty, batch");
    cli->add_option("DIR", *dir, "output folder of an exotendon command")->required();
    addSvgFlag(cli, *svg);
    return {cli, [dir, svg, &context] {
                const PlotOutcome outcome = makePlots(
                    *dir, findResource(plotScriptOf(*dir), context.argv0), kDefaultPython, *svg);
                (outcome.ok ? std::cout : std::cerr) << plotMessage(outcome) << "\n";
                return plotExitCode(outcome);
            }};
}

}  // namespace exotendon::app
