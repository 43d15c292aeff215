// A pipeline on the façade <exotendon/api.h> alone (no Simbody, no JSON; C++17 or C++20; NDEBUG
// kept): the installed model and default stride, a stiffness sweep looked up by value, one
// forward condition, a small design map, and a bad file and a bad array refused with the
// library's message (every exotendon error is an exotendon::Error).
#include <exotendon/api.h>

#include <cstdio>
#include <iostream>
#include <string>

int main() {
    try {
        const std::string share = EXOTENDON_DATA_DIR;  // the package's exotendon_DATA_DIR
        const exotendon::Model model =
            exotendon::Model::fromFile(share + "/models/default_stride_calibrated.json");
        exotendon::StrideFiles files;  // the default stride, one periodic stride
        files.stride = share + "/data/default_stride.csv";
        files.cutting.periodic = true;
        const exotendon::LoadedStrides in = exotendon::loadStrides(model, files);
        const exotendon::SweepRun run = exotendon::sweep(model, in.strides);
        std::printf("W_total at K_EXO = 0.5 K_SEE: %.3f J\n", run.at(0.5).statistics->mean.wTotal);
        std::printf("sweet spot: k = %.3f K_SEE\n", run.sweetSpot().refinedKFraction);
        const exotendon::ForwardOutcome f =
            exotendon::forward(model, in.strides.front(), 0.5, exotendon::ActivationSource{});
        std::printf("forward W_total: %.3f J\n", f.summaries.front().wTotal);
        exotendon::DesignSpec spec = exotendon::defaultDesignSpec();
        spec.dimensions = {exotendon::parseMapDimension("k=0:0.5:1", "map")};
        const exotendon::DesignResult map = exotendon::design(model, in.strides, spec);
        std::printf("design map: %zu designs\n", map.rows.size());
        try {
            files.stride = share + "/data/no_such_trial.csv";
            exotendon::loadStrides(model, files);
        } catch (const exotendon::Error& e) {
            std::cout << "refused: " << e.what() << "\n";
        }
        exotendon::ArrayTrial bad{{0, 0.1}, {0, 0.1}, {1}};
        exotendon::stridesFromArrays(model, bad, {});
    } catch (const exotendon::InputError& e) {
        std::cout << "refused: " << e.what() << "\n";
        return 0;
    }
    return 1;
}
