// exotendon info: load the model and the strides and describe them.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "exotendon/core/Format.h"
#include "exotendon/core/Units.h"
#include "exotendon/io/ModelFile.h"
#include "exotendon/model/AnkleModel.h"
#include "exotendon/model/Geometry.h"

namespace exotendon::app {

Command addInfoCommand(CLI::App& app, const Context& context) {
    auto in = std::make_shared<InputOptions>();
    CLI::App* cli = app.add_subcommand("info", "load the model and the strides and describe them");
    in->addTo(*cli);
    return {cli, [in, &context] {
                const std::string modelPath = in->modelPath(context);
                const ModelParams params = loadModelFile(modelPath);
                const AnkleModel model(params);
                const InputOptions::Loaded loaded = in->loadStrides(params, context);
                printWarnings(loaded.warnings);
                std::cout << "model: " << params.name << " (" << modelPath << ")\n"
                          << "input: " << loaded.description << "\n";
                auto range = [](const std::vector<double>& v, double scale, const char* f) {
                    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
                    return formatValue(f, *lo * scale) + " .. " + formatValue(f, *hi * scale);
                };
                for (const Stride& s : loaded.strides) {
                    const Geometry g = calcGeometry(model, s.angle);
                    std::cout << "stride " << s.index << ": " << formatValue("%.4f", s.duration())
                              << " s, " << s.size() << " samples"
                              << (s.periodic ? " (periodic)" : "") << "\n"
                              << "  ankle angle      "
                              << range(s.angle, units::toDegrees(1.0), "%.2f") << " deg\n"
                              << "  PF moment        " << range(s.pfMoment, 1, "%.1f") << " N m\n"
                              << "  MTU length       " << range(g.length, 1000, "%.2f") << " mm\n"
                              << "  moment arm       " << range(g.momentArm, 1000, "%.2f")
                              << " mm\n";
                }
                return 0;
            }};
}

}  // namespace exotendon::app
