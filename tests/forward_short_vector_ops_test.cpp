// installShortVectorOps (forward/ShortVectorOps.h): every replaced operation gives the bits of
// SUNDIALS' serial implementation, in each of its special cases (coefficients ±1, a = ±b, 0, the
// result aliasing an operand) and for the lengths of the forward models (1 to 4) and longer.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <cstring>
#include <random>
#include <vector>

#include "exotendon/forward/ShortVectorOps.h"

namespace exotendon {
namespace {

class ShortVectorOpsTest : public ::testing::TestWithParam<int> {
  protected:
    void SetUp() override {
        ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
        n_ = GetParam();
        reference_ = N_VNew_Serial(n_, context_);
        ASSERT_EQ(N_VEnableFusedOps_Serial(reference_, SUNTRUE), 0);
        fast_ = N_VClone(reference_);
        installShortVectorOps(fast_);
    }
    void TearDown() override {
        for (N_Vector v : vectors_) N_VDestroy(v);
        N_VDestroy(fast_);
        N_VDestroy(reference_);
        SUNContext_Free(&context_);
    }
    // k vectors of each kind with the same random contents (and a few exact zeros and ones)
    void make(int k) {
        std::mt19937_64 rng(42 + k);
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        ref_.clear();
        fst_.clear();
        for (int i = 0; i < k; ++i) {
            N_Vector r = N_VClone(reference_), f = N_VClone(fast_);
            vectors_.push_back(r);
            vectors_.push_back(f);
            for (sunindextype j = 0; j < n_; ++j) {
                const double x = (j + i) % 5 == 0 ? 0.0 : (j + i) % 7 == 0 ? 1.0 : u(rng);
                NV_Ith_S(r, j) = x;
                NV_Ith_S(f, j) = x;
            }
            ref_.push_back(r);
            fst_.push_back(f);
        }
    }
    void expectSameBits(const char* what) {
        for (std::size_t i = 0; i < ref_.size(); ++i)
            for (sunindextype j = 0; j < n_; ++j) {
                const double a = NV_Ith_S(ref_[i], j), b = NV_Ith_S(fst_[i], j);
                EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0)
                    << what << ": vector " << i << "[" << j << "] " << a << " vs " << b;
            }
    }
    SUNContext context_ = nullptr;
    sunindextype n_ = 0;
    N_Vector reference_ = nullptr, fast_ = nullptr;
    std::vector<N_Vector> vectors_, ref_, fst_;
};

const double kCoefficients[] = {1.0, -1.0, 0.0, 0.5, -0.5, 2.0, 1.0 / 3.0, -1e-300};

TEST_P(ShortVectorOpsTest, TheOperationsTableIsReplacedAndClonesShareIt) {
    EXPECT_NE(fast_->ops->nvlinearsum, reference_->ops->nvlinearsum);
    EXPECT_NE(fast_->ops->nvwrmsnorm, reference_->ops->nvwrmsnorm);
    N_Vector clone = N_VClone(fast_);
    EXPECT_EQ(clone->ops->nvlinearsum, fast_->ops->nvlinearsum);
    EXPECT_EQ(clone->ops->nvscaleaddmulti, fast_->ops->nvscaleaddmulti);
    N_VDestroy(clone);
}

TEST_P(ShortVectorOpsTest, LinearSumInEveryCaseAndAliasing) {
    for (double a : kCoefficients)
        for (double b : kCoefficients)
            for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
                make(3);
                auto run = [&](std::vector<N_Vector>& v) {
                    N_Vector z = alias == 0 ? v[2] : alias == 1 ? v[0] : v[1];
                    N_VLinearSum(a, v[0], b, v[1], z);
                };
                run(ref_);
                run(fst_);
                expectSameBits("N_VLinearSum");
            }
    // a = -b and a = b with coefficients other than ±1
    for (double a : {0.25, -3.0}) {
        for (double b : {a, -a}) {
            make(3);
            N_VLinearSum(a, ref_[0], b, ref_[1], ref_[2]);
            N_VLinearSum(a, fst_[0], b, fst_[1], fst_[2]);
            expectSameBits("N_VLinearSum a = ±b");
        }
    }
}

TEST_P(ShortVectorOpsTest, ScaleAndWrmsNorm) {
    for (double c : kCoefficients)
        for (bool inPlace : {false, true}) {
            make(2);
            N_VScale(c, ref_[0], inPlace ? ref_[0] : ref_[1]);
            N_VScale(c, fst_[0], inPlace ? fst_[0] : fst_[1]);
            expectSameBits("N_VScale");
        }
    make(2);
    N_VAbs(ref_[1], ref_[1]);
    N_VAbs(fst_[1], fst_[1]);
    const double r = N_VWrmsNorm(ref_[0], ref_[1]), f = N_VWrmsNorm(fst_[0], fst_[1]);
    EXPECT_EQ(std::memcmp(&r, &f, sizeof r), 0) << r << " vs " << f;
}

TEST_P(ShortVectorOpsTest, LinearCombinationAndScaleAddMulti) {
    for (int nvec = 1; nvec <= 6; ++nvec)
        for (int alias = 0; alias < 2; ++alias)  // z separate, z = X[0]
            for (double c0 : {1.0, -1.0, 0.75}) {
                make(nvec + 1);
                std::vector<double> c(nvec);
                for (int i = 0; i < nvec; ++i) c[i] = i == 0 ? c0 : kCoefficients[(i * 3) % 8];
                auto run = [&](std::vector<N_Vector>& v) {
                    N_Vector z = alias == 1 ? v[0] : v[nvec];
                    ASSERT_EQ(N_VLinearCombination(nvec, c.data(), v.data(), z), 0);
                };
                run(ref_);
                run(fst_);
                expectSameBits("N_VLinearCombination");
            }
    for (int nvec = 1; nvec <= 6; ++nvec)
        for (bool inPlace : {false, true}) {
            make(2 * nvec + 1);
            std::vector<double> a(nvec);
            for (int i = 0; i < nvec; ++i) a[i] = kCoefficients[(i * 5 + 1) % 8];
            auto run = [&](std::vector<N_Vector>& v) {
                N_Vector* Y = v.data() + 1;
                N_Vector* Z = inPlace ? Y : v.data() + 1 + nvec;
                ASSERT_EQ(N_VScaleAddMulti(nvec, a.data(), v[0], Y, Z), 0);
            };
            run(ref_);
            run(fst_);
            expectSameBits("N_VScaleAddMulti");
        }
}

INSTANTIATE_TEST_SUITE_P(Lengths, ShortVectorOpsTest, ::testing::Values(1, 2, 3, 4, 9));

TEST(ShortVectorOps, RefusesAVectorThatIsNotSerial) {
    EXPECT_ANY_THROW(installShortVectorOps(nullptr));
}

}  // namespace
}  // namespace exotendon
