#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "exotendon/io/ModelFile.h"
#include "support/TestParams.h"

namespace exotendon {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBaseline = std::string(EXOTENDON_SOURCE_DIR) + "/models/baseline.json";

json baselineJson() {
    std::ifstream in(kBaseline);
    return json::parse(in);
}

fs::path freshDir() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir =
        fs::temp_directory_path() / ("exotendon_io_model_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// "/muscle/curves/set" -> "muscle.curves.set"
std::string dotted(const std::string& pointer) {
    std::string key = pointer.substr(1);
    for (char& c : key)
        if (c == '/') c = '.';
    return key;
}

/// The ParameterError that parsing `j` must raise.
ParameterError parameterError(const json& j) {
    try {
        parseModelJson(j.dump(2), "test.json");
    } catch (const ParameterError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted:\n" << j.dump(2);
    return ParameterError("none", "");
}

void expectSame(const ModelParams& a, const ModelParams& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.body.mass, b.body.mass);
    EXPECT_EQ(a.body.height, b.body.height);
    EXPECT_EQ(a.body.shankLength, b.body.shankLength);
    EXPECT_EQ(a.body.shankMassFraction, b.body.shankMassFraction);
    EXPECT_EQ(a.body.shankComFraction, b.body.shankComFraction);
    EXPECT_EQ(a.body.shankGyrationFraction, b.body.shankGyrationFraction);
    EXPECT_EQ(a.body.footMassFraction, b.body.footMassFraction);
    EXPECT_EQ(a.body.footLengthFraction, b.body.footLengthFraction);
    EXPECT_EQ(a.body.footComFraction, b.body.footComFraction);
    EXPECT_EQ(a.body.footGyrationFraction, b.body.footGyrationFraction);
    EXPECT_EQ(a.body.anthropometrySource, b.body.anthropometrySource);
    EXPECT_EQ(a.muscle.maxIsometricForce, b.muscle.maxIsometricForce);
    EXPECT_EQ(a.muscle.maxShorteningVelocity, b.muscle.maxShorteningVelocity);
    EXPECT_EQ(a.muscle.optimalFascicleLength, b.muscle.optimalFascicleLength);
    EXPECT_EQ(a.muscle.tendonSlackLength, b.muscle.tendonSlackLength);
    EXPECT_EQ(a.muscle.tendonStiffness, b.muscle.tendonStiffness);
    EXPECT_EQ(a.muscle.curves.curveSet, b.muscle.curves.curveSet);
    EXPECT_EQ(a.muscle.curves.flWidth, b.muscle.curves.flWidth);
    EXPECT_EQ(a.muscle.curves.flResidual, b.muscle.curves.flResidual);
    EXPECT_EQ(a.muscle.curves.fvShapeK, b.muscle.curves.fvShapeK);
    EXPECT_EQ(a.muscle.curves.fvEccentricN, b.muscle.curves.fvEccentricN);
    EXPECT_EQ(a.muscle.curves.fvEccentricSlope, b.muscle.curves.fvEccentricSlope);
    EXPECT_EQ(a.geometry.mtuRestLength, b.geometry.mtuRestLength);
    EXPECT_EQ(a.geometry.insertionPosterior, b.geometry.insertionPosterior);
    EXPECT_EQ(a.muscle.metabolics.specificTension, b.muscle.metabolics.specificTension);
    EXPECT_EQ(a.muscle.metabolics.density, b.muscle.metabolics.density);
    EXPECT_EQ(a.muscle.metabolics.slowTwitchFraction, b.muscle.metabolics.slowTwitchFraction);
    ASSERT_EQ(a.hasDorsiflexor, b.hasDorsiflexor);
    if (!a.hasDorsiflexor) return;
    const DorsiflexorParams &x = a.dorsiflexor, &y = b.dorsiflexor;
    EXPECT_EQ(x.muscle.maxIsometricForce, y.muscle.maxIsometricForce);
    EXPECT_EQ(x.muscle.maxShorteningVelocity, y.muscle.maxShorteningVelocity);
    EXPECT_EQ(x.muscle.optimalFascicleLength, y.muscle.optimalFascicleLength);
    EXPECT_EQ(x.muscle.tendonSlackLength, y.muscle.tendonSlackLength);
    EXPECT_EQ(x.muscle.tendonStiffness, y.muscle.tendonStiffness);
    EXPECT_EQ(x.muscle.metabolics.specificTension, y.muscle.metabolics.specificTension);
    EXPECT_EQ(x.muscle.metabolics.density, y.muscle.metabolics.density);
    EXPECT_EQ(x.muscle.metabolics.slowTwitchFraction, y.muscle.metabolics.slowTwitchFraction);
    EXPECT_EQ(x.mtuRestLength, y.mtuRestLength);
    EXPECT_EQ(x.insertionAnterior, y.insertionAnterior);
}

TEST(IoModelFile, BaselineHasTheValuesOfSpecSection2) {
    const ModelParams p = loadModelFile(kBaseline);
    EXPECT_EQ(p.name, "M_bio");
    EXPECT_EQ(p.body.mass, 70.0);
    EXPECT_EQ(p.body.height, 1.70);
    EXPECT_EQ(p.body.shankLength, 0.40);
    EXPECT_EQ(p.muscle.maxIsometricForce, 6000.0);
    EXPECT_EQ(p.muscle.maxShorteningVelocity, 0.326);
    EXPECT_EQ(p.geometry.mtuRestLength, 0.366);
    EXPECT_EQ(p.muscle.optimalFascicleLength, 0.039528);
    EXPECT_NEAR(p.muscle.optimalFascicleLength / p.geometry.mtuRestLength, 0.108, 1e-12);
    EXPECT_EQ(p.muscle.tendonSlackLength, 0.326472);
    EXPECT_EQ(p.muscle.tendonStiffness, 315.4e3);  // 315.4 N/mm
    EXPECT_EQ(p.muscle.curves.curveSet, "geyer2010");
    EXPECT_FALSE(p.description.empty());
    EXPECT_TRUE(contains(p.body.anthropometrySource, "Winter"));
    // and everything else as the hand-built test parameters
    ModelParams expected = test::baselineParams();
    expected.description = p.description;
    expected.body.anthropometrySource = p.body.anthropometrySource;
    expectSame(p, expected);
}

TEST(IoModelFile, SaveWritesTheLayoutOfTheBaselineFile) {
    const json written = json::parse(modelToJson(loadModelFile(kBaseline)));
    EXPECT_EQ(written, baselineJson());
    const std::string text = modelToJson(loadModelFile(kBaseline));
    EXPECT_EQ(text.rfind("{\n  \"format\": \"exotendon-model-1\",\n  \"name\": \"M_bio\",", 0), 0u)
        << text;
}

TEST(IoModelFile, EveryParameterRoundTrips) {
    const fs::path dir = freshDir();
    ModelParams p = test::baselineParams();
    p.name = "M_test \"quoted\" ünï";
    p.description = "line one\nline two\ttab";
    p.body.anthropometrySource = "made up";
    // distinct values with long binary expansions
    p.body.mass = 71.0 / 3.0;
    p.body.height = 1.0 + 0.1 + 0.2 + 0.4;
    p.body.shankLength = 0.4 + 1e-15;
    p.body.shankMassFraction = 0.1 / 3.0;
    p.body.shankComFraction = 0.43 + 1.0 / 7000.0;
    p.body.shankGyrationFraction = 0.3 + 1e-17;
    p.body.footMassFraction = 1.0 / 69.0;
    p.body.footLengthFraction = 0.15 + 1.0 / 999.0;
    p.body.footComFraction = 0.5 - 1e-9;
    p.body.footGyrationFraction = 0.47 + 1.0 / 3e5;
    p.muscle.maxIsometricForce = 6000.0 + 1.0 / 3.0;
    p.muscle.maxShorteningVelocity = 0.3 + 1.0 / 37.0;
    p.muscle.tendonStiffness = 3.0e5 + 1.0 / 7.0;
    p.muscle.curves.flWidth = 0.56 + 1.0 / 3e3;
    p.muscle.curves.flResidual = 0.05 + 1.0 / 3e4;
    p.muscle.curves.fvShapeK = 5.0 + 1.0 / 9.0;
    p.muscle.curves.fvEccentricN = 1.5 + 1.0 / 11.0;
    p.muscle.curves.fvEccentricSlope = 7.56 + 1.0 / 13.0;
    p.geometry.mtuRestLength = 0.366 + 1.0 / 3e4;
    p.geometry.insertionPosterior = 0.041 + 1.0 / 3e5;
    p.muscle.optimalFascicleLength = p.geometry.mtuRestLength * 0.108;
    p.muscle.tendonSlackLength = p.geometry.mtuRestLength - p.muscle.optimalFascicleLength;
    const std::string path = (dir / "model.json").string();
    saveModelFile(path, p);
    expectSame(loadModelFile(path), p);
    expectSame(parseModelJson(modelToJson(p), "text"), p);
    // empty optional strings are left out and come back empty
    p.description.clear();
    p.body.anthropometrySource.clear();
    EXPECT_FALSE(contains(modelToJson(p), "description"));
    EXPECT_FALSE(contains(modelToJson(p), "anthropometry_source"));
    expectSame(parseModelJson(modelToJson(p), "text"), p);
    fs::remove_all(dir);
}

TEST(IoModelFile, EveryNumericKeyRejectsInvalidValuesByName) {
    const json base = baselineJson();
    const json flat = base.flatten();
    std::size_t numeric = 0;
    for (const auto& item : flat.items()) {
        if (!item.value().is_number()) continue;
        ++numeric;
        const std::string key = dotted(item.key());
        const bool fraction = contains(key, "fraction") || contains(key, "residual");
        std::vector<json> bad = {-1.0, 0.0, "1.0", nullptr, true, json::array({1.0}), -1e300};
        if (fraction) bad.push_back(1.0);
        if (fraction) bad.push_back(1.5);
        if (contains(key, "eccentric_N")) bad.push_back(1.0);
        for (const json& value : bad) {
            SCOPED_TRACE(key + " = " + value.dump());
            json j = base;
            j[json::json_pointer(item.key())] = value;
            const ParameterError e = parameterError(j);
            EXPECT_EQ(e.key(), key) << e.what();
            EXPECT_TRUE(contains(e.what(), "test.json")) << e.what();
        }
        json j = base;
        j[json::json_pointer(item.key())] = "abc";
        EXPECT_TRUE(contains(parameterError(j).what(), "expected a number, got string"));
    }
    EXPECT_EQ(numeric, 35u);  // 22 of §2-§4, 3 metabolic of the PF, 10 of the dorsiflexor
}

TEST(IoModelFile, MissingKeysAreNamed) {
    const json base = baselineJson();
    const json flat = base.flatten();  // a named object: items() refers to it
    for (const auto& item : flat.items()) {
        const std::string key = dotted(item.key());
        json j = base;
        const std::size_t slash = item.key().rfind('/');
        j[json::json_pointer(item.key().substr(0, slash))].erase(item.key().substr(slash + 1));
        if (key == "description" || key == "body.anthropometry_source" ||
            key == "dorsiflexor.source") {
            EXPECT_NO_THROW(parseModelJson(j.dump(), "test.json")) << key;
            continue;
        }
        SCOPED_TRACE(key);
        const ParameterError e = parameterError(j);
        EXPECT_EQ(e.key(), key);
        EXPECT_TRUE(contains(e.what(), "missing")) << e.what();
    }
    json j = base;
    j.erase("geometry");
    EXPECT_EQ(parameterError(j).key(), "geometry.mtu_rest_length_m");
    j = base;
    j["muscle"]["curves"] = 5;
    EXPECT_EQ(parameterError(j).key(), "muscle.curves");
}

TEST(IoModelFile, UnknownAndDuplicateKeysAreNamed) {
    json j = baselineJson();
    j["body"]["mas_kg"] = 70.0;  // a typo
    ParameterError e = parameterError(j);
    EXPECT_EQ(e.key(), "body.mas_kg");
    EXPECT_TRUE(contains(e.what(), "unknown key")) << e.what();
    EXPECT_TRUE(contains(e.what(), "mass_kg,")) << e.what();  // says what is expected

    j = baselineJson();
    j["exo_stiffness"] = 1.0;
    j["muscle"]["curves"]["extra"] = 1.0;
    e = parameterError(j);
    EXPECT_EQ(e.key(), "exo_stiffness");
    EXPECT_TRUE(contains(e.what(), "muscle.curves.extra")) << e.what();

    const std::string twice =
        R"({"format": "exotendon-model-1", "body": {"mass_kg": 1, "mass_kg": 2}})";
    try {
        parseModelJson(twice, "twice.json");
        FAIL() << "duplicate key accepted";
    } catch (const ParameterError& err) {
        EXPECT_EQ(err.key(), "body.mass_kg");
        EXPECT_TRUE(contains(err.what(), "given twice"));
    }
}

TEST(IoModelFile, FormatAndCurveSet) {
    json j = baselineJson();
    j["format"] = "exotendon-model-2";
    EXPECT_EQ(parameterError(j).key(), "format");
    j.erase("format");
    EXPECT_EQ(parameterError(j).key(), "format");
    j = baselineJson();
    j["muscle"]["curves"]["set"] = "hill1938";
    const ParameterError e = parameterError(j);
    EXPECT_EQ(e.key(), "muscle.curves.set");
    EXPECT_TRUE(contains(e.what(), "geyer2010")) << e.what();
    j["muscle"]["curves"]["set"] = 1;
    EXPECT_EQ(parameterError(j).key(), "muscle.curves.set");
    j = baselineJson();
    j["name"] = "";
    EXPECT_EQ(parameterError(j).key(), "name");
}

TEST(IoModelFile, GeometryRelationsAndTheTendonSlackLengthBound) {
    // §2: L_SEE0 is free of L_MTU0 − L_CE0 within L_MTU0 − L_SEE0 ∈ [0.5, 1.5]·L_CE0, i.e.
    // L_SEE0 ∈ [0.366 − 1.5·0.039528, 0.366 − 0.5·0.039528] = [0.306708, 0.346236] m.
    json j = baselineJson();
    j["muscle"]["tendon_slack_length_m"] = 0.3265;  // differs from L_MTU0 − L_CE0: allowed
    EXPECT_EQ(parseModelJson(j.dump(), "ok.json").muscle.tendonSlackLength, 0.3265);
    j["muscle"]["tendon_slack_length_m"] = 0.306709;  // just inside the lower bound
    EXPECT_NO_THROW(parseModelJson(j.dump(), "ok.json"));
    j["muscle"]["tendon_slack_length_m"] = 0.346235;  // just inside the upper bound
    EXPECT_NO_THROW(parseModelJson(j.dump(), "ok.json"));
    j["muscle"]["tendon_slack_length_m"] = 0.3067;  // unloaded fascicle 1.5002 L_CE0
    ParameterError e = parameterError(j);
    EXPECT_EQ(e.key(), "muscle.tendon_slack_length_m");
    EXPECT_TRUE(contains(e.what(), "outside [0.5, 1.5] L_CE0")) << e.what();
    EXPECT_TRUE(contains(e.what(), "[0.306708, 0.346236] m")) << e.what();
    j["muscle"]["tendon_slack_length_m"] = 0.34624;  // unloaded fascicle 0.4999 L_CE0
    EXPECT_EQ(parameterError(j).key(), "muscle.tendon_slack_length_m");

    j = baselineJson();
    j["geometry"]["insertion_posterior_m"] = 0.366;
    EXPECT_EQ(parameterError(j).key(), "geometry.insertion_posterior_m");
    j = baselineJson();
    j["muscle"]["optimal_fascicle_length_m"] = 0.4;
    EXPECT_EQ(parameterError(j).key(), "muscle.optimal_fascicle_length_m");
    j = baselineJson();
    j["muscle"]["tendon_slack_length_m"] = 0.5;
    EXPECT_EQ(parameterError(j).key(), "muscle.tendon_slack_length_m");
    j = baselineJson();
    j["body"]["shank_length_m"] = 1.8;
    EXPECT_EQ(parameterError(j).key(), "body.shank_length_m");
}

TEST(IoModelFile, ImplausibleValuesNameTheUnitSlip) {
    // Unit slips pass the sign and fraction rules but not the plausible ranges (plausibleRanges):
    // each is refused naming the dotted key, the value, the range and the likely slip.
    struct Slip {
        const char* pointer;
        double value;
        const char* fragment;
    };
    const std::vector<Slip> slips = {
        {"/body/mass_kg", 70000,
         "70000 kg is outside the plausible range 20 to 300 kg (is it a mass in grams?)"},
        {"/body/mass_kg", 0.07,
         "0.07 kg is outside the plausible range 20 to 300 kg (is it a mass in tonnes?)"},
        {"/body/height_m", 170,
         "170 m is outside the plausible range 1 to 2.5 m (is it a height in cm or mm?)"},
        {"/body/shank_length_m", 40, "40 m is outside the plausible range 0.2 to 0.7 m"},
        {"/body/shank_mass_fraction", 0.9, "0.9 is outside the plausible range 0.02 to 0.1"},
        {"/body/foot_mass_fraction", 0.5, "0.5 is outside the plausible range 0.005 to 0.05"},
        {"/muscle/max_isometric_force_N", 6,
         "6 N is outside the plausible range 100 to 50000 N (is it a force in kN?)"},
        {"/muscle/tendon_stiffness_N_per_m", 315.4,
         "315.4 N/m is outside the plausible range 10000 to 1e+07 N/m (is it a stiffness in N/mm "
         "or kN/m?)"},
        {"/dorsiflexor/max_isometric_force_N", 2.1168, "(is it a force in kN?)"},
        {"/dorsiflexor/tendon_stiffness_N_per_m", 151.984, "(is it a stiffness in N/mm or kN/m?)"},
    };
    for (const Slip& slip : slips) {
        SCOPED_TRACE(slip.pointer);
        json j = baselineJson();
        j[json::json_pointer(slip.pointer)] = slip.value;
        const ParameterError e = parameterError(j);
        EXPECT_EQ(e.key(), dotted(slip.pointer));
        EXPECT_TRUE(contains(e.what(), "test.json")) << e.what();
        EXPECT_TRUE(contains(e.what(), slip.fragment)) << e.what();
        // validateModel (uncertainty draws, code-built models) applies the same ranges
        ModelParams p = loadModelFile(kBaseline);
        modelNumber(p, dotted(slip.pointer)) = slip.value;
        EXPECT_THROW(validateModel(p, "drawn"), ParameterError);
    }
    // the bounds themselves are plausible values
    json j = baselineJson();
    j["body"]["mass_kg"] = 20.0;
    j["body"]["height_m"] = 2.5;
    j["muscle"]["max_isometric_force_N"] = 50000.0;
    j["muscle"]["tendon_stiffness_N_per_m"] = 1e4;
    EXPECT_NO_THROW(parseModelJson(j.dump(), "bounds.json"));
    // every model file of the project loads
    for (const char* name : {"baseline.json", "default_stride_calibrated.json"})
        EXPECT_NO_THROW(loadModelFile(std::string(EXOTENDON_SOURCE_DIR) + "/models/" + name))
            << name;
}

TEST(IoModelFile, SyntaxErrorsGiveLineAndColumn) {
    const std::string text = "{\n  \"format\": \"exotendon-model-1\",\n  \"name\": ,\n}\n";
    try {
        parseModelJson(text, "bad.json");
        FAIL() << "syntax error accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "bad.json");
        EXPECT_EQ(e.line(), 3u);
        EXPECT_EQ(e.column(), "11");
        EXPECT_TRUE(contains(e.what(), "JSON syntax error")) << e.what();
    }
    EXPECT_THROW(parseModelJson("[1, 2]", "array.json"), InputError);
    EXPECT_THROW(parseModelJson("", "empty.json"), InputError);
    EXPECT_THROW(parseModelJson(R"({"format": 1e999})", "overflow.json"), InputError);
}

TEST(IoModelFile, FileErrors) {
    const fs::path dir = freshDir();
    EXPECT_THROW(loadModelFile((dir / "missing.json").string()), InputError);
    ModelParams p = test::baselineParams();
    EXPECT_THROW(saveModelFile((dir / "no" / "dir" / "m.json").string(), p), InputError);
    p.muscle.tendonStiffness = std::numeric_limits<double>::quiet_NaN();
    try {
        saveModelFile((dir / "nan.json").string(), p);
        FAIL() << "NaN saved";
    } catch (const ParameterError& e) {
        EXPECT_EQ(e.key(), "muscle.tendon_stiffness_N_per_m");
    }
    p = test::baselineParams();
    p.body.mass = -70.0;
    EXPECT_THROW(saveModelFile((dir / "neg.json").string(), p), ParameterError);
    EXPECT_FALSE(fs::exists(dir / "nan.json"));
    EXPECT_FALSE(fs::exists(dir / "neg.json"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace exotendon

namespace exotendon {
namespace {

TEST(IoModelFile, MetabolicsAndDorsiflexorBlocksAreOptional) {
    json j = baselineJson();
    j["muscle"].erase("metabolics");
    j.erase("dorsiflexor");
    const ModelParams p = parseModelJson(j.dump(), "old.json");
    EXPECT_FALSE(p.hasDorsiflexor);
    // OpenSim 4.6's probe defaults (docs/model.md §12)
    EXPECT_EQ(p.muscle.metabolics.specificTension, 0.25e6);
    EXPECT_EQ(p.muscle.metabolics.density, 1059.7);
    EXPECT_EQ(p.muscle.metabolics.slowTwitchFraction, 0.5);
    const json written = json::parse(modelToJson(p));
    EXPECT_FALSE(written.contains("dorsiflexor"));
    EXPECT_EQ(written["muscle"]["metabolics"]["slow_twitch_fraction"].get<double>(), 0.5);
    // the baseline file's own blocks, and the dorsiflexor's curves are the plantarflexors'
    const ModelParams b = loadModelFile(kBaseline);
    ASSERT_TRUE(b.hasDorsiflexor);
    EXPECT_EQ(b.muscle.metabolics.slowTwitchFraction, 0.67);
    EXPECT_EQ(b.dorsiflexor.muscle.metabolics.slowTwitchFraction, 0.7);
    EXPECT_EQ(b.dorsiflexor.muscle.maxIsometricForce, 2116.8);
    EXPECT_EQ(b.dorsiflexor.muscle.curves.flWidth, b.muscle.curves.flWidth);
    EXPECT_EQ(b.dorsiflexor.muscle.curves.curveSet, "geyer2010");
    EXPECT_TRUE(contains(b.dorsiflexor.source, "Rajagopal")) << b.dorsiflexor.source;
    // round trip of dorsiflexor values with long binary expansions; its curves follow the PF's
    ModelParams q = b;
    q.muscle.curves.flWidth = 0.56 + 1.0 / 3e3;
    q.dorsiflexor.muscle.maxIsometricForce = 2000 + 1.0 / 3.0;
    q.dorsiflexor.muscle.tendonStiffness = 1.5e5 + 1.0 / 7.0;
    q.dorsiflexor.muscle.metabolics.slowTwitchFraction = 0.7 + 1.0 / 3e4;
    q.dorsiflexor.insertionAnterior = 0.04 + 1e-15;
    q.dorsiflexor.source = "made up";
    const ModelParams back = parseModelJson(modelToJson(q), "q.json");
    EXPECT_EQ(back.dorsiflexor.muscle.maxIsometricForce, q.dorsiflexor.muscle.maxIsometricForce);
    EXPECT_EQ(back.dorsiflexor.muscle.tendonStiffness, q.dorsiflexor.muscle.tendonStiffness);
    EXPECT_EQ(back.dorsiflexor.muscle.metabolics.slowTwitchFraction,
              q.dorsiflexor.muscle.metabolics.slowTwitchFraction);
    EXPECT_EQ(back.dorsiflexor.insertionAnterior, q.dorsiflexor.insertionAnterior);
    EXPECT_EQ(back.dorsiflexor.source, "made up");
    EXPECT_EQ(back.dorsiflexor.muscle.curves.flWidth, q.muscle.curves.flWidth);
    // K_SEE,DF = F_max/(ε0·L_SEE0), ε0 = 0.049 (the source model's tendon strain at F_max)
    EXPECT_NEAR(b.dorsiflexor.muscle.tendonStiffness, 2116.8 / (0.049 * 0.28424), 1.0);
    // its unit is unloaded at L_CE0 at θ = 0: L_DF0 = L_CE0 + L_SEE0
    EXPECT_NEAR(b.dorsiflexor.mtuRestLength,
                b.dorsiflexor.muscle.optimalFascicleLength + b.dorsiflexor.muscle.tendonSlackLength,
                1e-12);
}

TEST(IoModelFile, DorsiflexorAndMetabolicKeysAreCheckedByName) {
    json j = baselineJson();
    j["dorsiflexor"]["metabolics"]["slow_twitch_fraction"] = 1.5;
    EXPECT_EQ(parameterError(j).key(), "dorsiflexor.metabolics.slow_twitch_fraction");
    j = baselineJson();
    j["muscle"]["metabolics"]["density_kg_per_m3"] = -1;
    EXPECT_EQ(parameterError(j).key(), "muscle.metabolics.density_kg_per_m3");
    j = baselineJson();
    j["muscle"]["metabolics"].erase("specific_tension_Pa");  // a block given is given whole
    EXPECT_EQ(parameterError(j).key(), "muscle.metabolics.specific_tension_Pa");
    j = baselineJson();
    j["dorsiflexor"]["moment_arm_m"] = 0.04;
    EXPECT_EQ(parameterError(j).key(), "dorsiflexor.moment_arm_m");
    j = baselineJson();
    j["dorsiflexor"].erase("insertion_anterior_m");
    EXPECT_EQ(parameterError(j).key(), "dorsiflexor.insertion_anterior_m");
    j = baselineJson();
    j["dorsiflexor"]["tendon_slack_length_m"] = 0.2;  // unloaded fascicle 0.166 m > 1.5 L_CE0
    const ParameterError e = parameterError(j);
    EXPECT_EQ(e.key(), "dorsiflexor.tendon_slack_length_m");
    EXPECT_TRUE(contains(e.what(), "L_CE0")) << e.what();
    j = baselineJson();
    j["dorsiflexor"]["mtu_rest_length_m"] = 0.45;  // its origin would lie above the knee
    j["dorsiflexor"]["tendon_slack_length_m"] = 0.37;
    EXPECT_EQ(parameterError(j).key(), "dorsiflexor.mtu_rest_length_m");
    j = baselineJson();
    j["dorsiflexor"]["insertion_anterior_m"] = 0.5;
    EXPECT_EQ(parameterError(j).key(), "dorsiflexor.insertion_anterior_m");
}

}  // namespace
}  // namespace exotendon
