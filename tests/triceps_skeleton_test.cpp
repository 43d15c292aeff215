// The Simbody skeleton of the split triceps (§13.2): a thigh on a knee pin above the ankle model's
// shank and foot; the gastrocnemius's path through the stations Simbody realizes equals the
// closed form of core/Triceps.h at every posture of a grid, wrapped and straight.
#include <gtest/gtest.h>

#include "exotendon/io/ModelFile.h"
#include "exotendon/io/TricepsFile.h"
#include "exotendon/model/TricepsSkeleton.h"
#include "support/Paths.h"

namespace exotendon {
namespace {

TEST(TricepsSkeleton, GastrocnemiusPathEqualsTheClosedFormAtEveryPosture) {
    const ModelParams model =
        loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
    const TricepsParams t = loadTricepsFile(test::sourceFile(kDefaultTricepsFile), model);
    const TricepsSkeleton skeleton(t);
    int wrapped = 0, straight = 0;
    for (double ankle : {-0.35, -0.1, 0.0, 0.15, 0.3})
        for (double knee : {0.0, 0.3, 0.7, 1.2}) {
            const GastrocnemiusGeometry s = skeleton.calcGastrocnemiusGeometry(ankle, knee);
            const GastrocnemiusGeometry c = gastrocnemiusGeometry(t.gastrocnemiusPath, ankle, knee);
            EXPECT_NEAR(s.length, c.length, 1e-12) << ankle << " " << knee;
            EXPECT_NEAR(s.ankleMomentArm, c.ankleMomentArm, 1e-12) << ankle << " " << knee;
            EXPECT_NEAR(s.kneeMomentArm, c.kneeMomentArm, 1e-12) << ankle << " " << knee;
            EXPECT_EQ(s.wrapped, c.wrapped);
            (c.wrapped ? wrapped : straight) += 1;
        }
    EXPECT_GT(wrapped, 0);  // both kinds of path are compared
    EXPECT_GT(straight, 0);
}

TEST(TricepsSkeleton, TheKneePinTurnsTheThighAboutTheShanksZAxis) {
    // a flexed knee moves the origin backward (posterior, −x) and shortens the path: flexion
    // positive as OpenSim's knee_angle_r
    const ModelParams model =
        loadModelFile(test::sourceFile("models/default_stride_calibrated.json"));
    const TricepsSkeleton skeleton(loadTricepsFile(test::sourceFile(kDefaultTricepsFile), model));
    EXPECT_LT(skeleton.calcGastrocnemiusGeometry(0, 0.8).length,
              skeleton.calcGastrocnemiusGeometry(0, 0).length);
    EXPECT_GT(skeleton.calcGastrocnemiusGeometry(0, 0.8).kneeMomentArm, 0);
}

}  // namespace
}  // namespace exotendon
