#include "exotendon/forward/ShortVectorOps.h"

#include <nvector/nvector_serial.h>

#include <cmath>

#include "exotendon/core/Errors.h"

namespace exotendon {

namespace {

// The cases of N_VLinearSum_Serial, in its order, each with its expression per element:
// z = a·x + b·y.
void linearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype* xd = NV_DATA_S(x);
    const sunrealtype* yd = NV_DATA_S(y);
    sunrealtype* zd = NV_DATA_S(z);
    // y ← a·x + y, x ← b·y + x (axpy: 1·v is v + u, −1·v is u − v)
    auto axpy = [n](sunrealtype c, const sunrealtype* u, sunrealtype* v) {
        if (c == 1.0)
            for (sunindextype i = 0; i < n; ++i) v[i] += u[i];
        else if (c == -1.0)
            for (sunindextype i = 0; i < n; ++i) v[i] -= u[i];
        else
            for (sunindextype i = 0; i < n; ++i) v[i] += c * u[i];
    };
    if (b == 1.0 && z == y) return axpy(a, xd, zd);
    if (a == 1.0 && z == x) return axpy(b, yd, zd);
    if (a == 1.0 && b == 1.0) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
        return;
    }
    if (a == 1.0 && b == -1.0) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
        return;
    }
    if (a == -1.0 && b == 1.0) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
        return;
    }
    if (a == 1.0 || b == 1.0) {  // c·u + v with the other coefficient c
        const bool aIsOne = a == 1.0;
        const sunrealtype c = aIsOne ? b : a;
        const sunrealtype* u = aIsOne ? yd : xd;
        const sunrealtype* v = aIsOne ? xd : yd;
        for (sunindextype i = 0; i < n; ++i) zd[i] = (c * u[i]) + v[i];
        return;
    }
    if (a == -1.0 || b == -1.0) {  // c·u − v
        const bool aIsMinusOne = a == -1.0;
        const sunrealtype c = aIsMinusOne ? b : a;
        const sunrealtype* u = aIsMinusOne ? yd : xd;
        const sunrealtype* v = aIsMinusOne ? xd : yd;
        for (sunindextype i = 0; i < n; ++i) zd[i] = (c * u[i]) - v[i];
        return;
    }
    if (a == b) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
        return;
    }
    if (a == -b) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
        return;
    }
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

// z = c·x (N_VScale_Serial: in place, copy, negation, product)
void scale(sunrealtype c, N_Vector x, N_Vector z) {
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype* xd = NV_DATA_S(x);
    sunrealtype* zd = NV_DATA_S(z);
    if (z == x) {
        for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
    } else if (c == 1.0) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
    } else if (c == -1.0) {
        for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
    } else {
        for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
    }
}

// ‖x‖_WRMS = sqrt(Σ (x_i·w_i)² / n), summed in index order
sunrealtype wrmsNorm(N_Vector x, N_Vector w) {
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype* xd = NV_DATA_S(x);
    const sunrealtype* wd = NV_DATA_S(w);
    sunrealtype sum = 0.0;
    for (sunindextype i = 0; i < n; ++i) {
        const sunrealtype p = xd[i] * wd[i];
        sum += p * p;
    }
    return std::sqrt(sum / static_cast<sunrealtype>(n));
}

// z = Σ c_i·X_i (N_VLinearCombination_Serial's cases: one term is a scaling, two a linear sum)
int linearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
    if (nvec < 1) return -1;
    if (nvec == 1) {
        scale(c[0], X[0], z);
        return 0;
    }
    if (nvec == 2) {
        linearSum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    const sunindextype n = NV_LENGTH_S(z);
    sunrealtype* zd = NV_DATA_S(z);
    if (X[0] == z) {
        if (c[0] != 1.0)
            for (sunindextype j = 0; j < n; ++j) zd[j] *= c[0];
    } else {
        const sunrealtype* x0 = NV_DATA_S(X[0]);
        for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
    }
    for (int i = 1; i < nvec; ++i) {
        const sunrealtype* xd = NV_DATA_S(X[i]);
        for (sunindextype j = 0; j < n; ++j) zd[j] += c[i] * xd[j];
    }
    return 0;
}

// Z_i = a_i·x + Y_i (N_VScaleAddMulti_Serial: one term is a linear sum; in place when Y is Z)
int scaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    if (nvec < 1) return -1;
    if (nvec == 1) {
        linearSum(a[0], x, 1.0, Y[0], Z[0]);
        return 0;
    }
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype* xd = NV_DATA_S(x);
    for (int i = 0; i < nvec; ++i) {
        const sunrealtype* yd = NV_DATA_S(Y[i]);
        sunrealtype* zd = NV_DATA_S(Z[i]);
        if (Y == Z)
            for (sunindextype j = 0; j < n; ++j) zd[j] += a[i] * xd[j];
        else
            for (sunindextype j = 0; j < n; ++j) zd[j] = a[i] * xd[j] + yd[j];
    }
    return 0;
}

}  // namespace

void installShortVectorOps(N_Vector v) {
    if (!v || !v->ops || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
        throw NumericalError("installShortVectorOps: not a serial N_Vector");
    v->ops->nvlinearsum = linearSum;
    v->ops->nvscale = scale;
    v->ops->nvwrmsnorm = wrmsNorm;
    v->ops->nvlinearcombination = linearCombination;
    v->ops->nvscaleaddmulti = scaleAddMulti;
}

}  // namespace exotendon
