/* Van der Pol's oscillator, stiff for large mu (1000 by default):
 *   x1' = x2,  x2' = mu (1 - x1^2) x2 - x1.
 * It provides fmi2GetDirectionalDerivative (the exact Jacobian) and counts the master's
 * work: `nfev` the calls of fmi2GetDerivatives, `steps` those of fmi2CompletedIntegratorStep,
 * `njac` those of fmi2GetDirectionalDerivative. */
#include "model.h"

enum { X1, DER_X1, X2, DER_X2, MU, STEPS, NFEV, NJAC };

const char *const MODEL_GUID = "{me-test-vanderpol}";
const int NX = 2, NZ = 0;
const fmi2ValueReference STATE_VR[] = {X1, X2}, DERIVATIVE_VR[] = {DER_X1, DER_X2};

void model_start(Model *m) {
    m->r[X1] = 2;
    m->r[X2] = 0;
    m->r[MU] = 1000;
}

void model_initialize(Model *m) { (void)m; }

void model_calculate(Model *m) {
    double x1 = m->r[X1], x2 = m->r[X2];
    m->r[DER_X1] = x2;
    m->r[DER_X2] = m->r[MU] * (1 - x1 * x1) * x2 - x1;
    m->r[STEPS] = m->n_steps;
    m->r[NFEV] = m->n_derivatives;
    m->r[NJAC] = m->n_directional;
}

void model_event_indicators(Model *m, double z[]) { (void)m; (void)z; }
void model_event(Model *m, fmi2EventInfo *info) { (void)m; (void)info; }

fmi2Status model_directional_derivative(Model *m, const fmi2ValueReference unknown[], size_t n_unknown,
                                        const fmi2ValueReference known[], size_t n_known,
                                        const fmi2Real dv_known[], fmi2Real dv_unknown[]) {
    double x1 = m->r[X1], x2 = m->r[X2], mu = m->r[MU];
    for (size_t u = 0; u < n_unknown; u++) {
        dv_unknown[u] = 0;
        for (size_t k = 0; k < n_known; k++) {
            double d; /* d unknown / d known */
            if (known[k] != X1 && known[k] != X2) return fmi2Error;
            if (unknown[u] == DER_X1)
                d = known[k] == X2 ? 1 : 0;
            else if (unknown[u] == DER_X2)
                d = known[k] == X1 ? -2 * mu * x1 * x2 - 1 : mu * (1 - x1 * x1);
            else
                return fmi2Error;
            dv_unknown[u] += d * dv_known[k];
        }
    }
    return fmi2OK;
}
