// Library errors name parameters, not a program's options (core/Errors.h SettingError): what()
// writes the plain names, a program its own options with render().
#include <gtest/gtest.h>

#include <cmath>

#include "exotendon/core/Errors.h"
#include "exotendon/gait/Strides.h"
#include "exotendon/gait/Trial.h"

namespace exotendon {
namespace {

std::string flag(const std::string& name) {
    return name == "resample" ? "--resample" : name == "periodic" ? "--periodic" : name;
}

TEST(CoreParameterError, WhatNamesParametersAndRenderNamesOptions) {
    const SettingError e("resample", "2", "needs at least 4 points; or give {periodic}", "f.sto");
    EXPECT_EQ(std::string(e.what()),
              "f.sto: resample = 2: needs at least 4 points; or give periodic");
    EXPECT_EQ(e.render(flag), "f.sto: --resample 2: needs at least 4 points; or give --periodic");
    EXPECT_EQ(e.parameter(), "resample");
    EXPECT_EQ(e.value(), "2");
    const SettingError noValue("periodic", "", "a {resample} text");
    EXPECT_EQ(std::string(noValue.what()), "periodic: a resample text");
    EXPECT_EQ(plainParameterNames("use {a} or {b}, not {"), "use a or b, not {");
}

TEST(CoreParameterError, CuttingNamesTheResampleParameter) {
    Trial trial;
    trial.source = "trial.mot";
    for (int i = 0; i <= 100; ++i) {
        trial.time.push_back(0.01 * i);
        trial.angle.push_back(0.1 * std::sin(0.06 * i));
        trial.pfMoment.push_back(50 * std::sin(0.06 * i));
    }
    Warnings w;
    try {
        cutStrides(trial, {0.1, 0.9}, 2, w);
        FAIL() << "resample = 2 accepted";
    } catch (const SettingError& e) {
        EXPECT_EQ(e.parameter(), "resample");
        EXPECT_EQ(e.render(flag).rfind("--resample 2: needs at least", 0), 0u) << e.render(flag);
        EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace exotendon
