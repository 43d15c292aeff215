// A stiffness sweep K_EXO = 0 ... 1 x K_SEE on the default stride, with the installed model
// calibrated on it (the main job's model, models/default_stride_calibrated.json), printing the
// clutch times and the sweet spot (what `exotendon sweep` prints, without writing files).
// Usage: sweep_default_stride [SHARE_DIR] (default: the package's data folder).
#include <exotendon/exotendon.h>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
    const std::string share = argc > 1 ? argv[1] : EXOTENDON_DATA_DIR;
    try {
        const exotendon::ModelParams params =
            exotendon::loadModelFile(share + "/models/default_stride_calibrated.json");
        const exotendon::AnkleModel model(params);
        exotendon::Warnings warnings;
        const exotendon::Stride stride =
            exotendon::loadStrideCsv(share + "/data/default_stride.csv", true, warnings);

        exotendon::SweepOptions options;
        for (int i = 0; i <= 10; ++i) options.stiffnessFractions.push_back(0.1 * i);
        options.keepSeries = false;  // summaries only
        const exotendon::SweepResult result = exotendon::runSweep(model, params, {stride}, options);

        std::cout << "model: " << params.name << " (" << share
                  << "/models/default_stride_calibrated.json)\n"
                  << exotendon::describeSweep(result, params);
        return 0;
    } catch (const exotendon::InputError& e) {
        std::cerr << "input error: " << e.what() << "\n";
        return 2;
    } catch (const exotendon::ParameterError& e) {
        std::cerr << "model parameter error: " << e.what() << "\n";
        return 3;
    } catch (const exotendon::NumericalError& e) {
        std::cerr << "numerical error: " << e.what() << "\n";
        return 4;
    }
}
