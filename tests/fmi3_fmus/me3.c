/* The FMI 3.0 Model Exchange layer of the test FMUs: the models of tests/me_fmus/ (model.h,
 * <Model>.c, the same equations as their FMI 2.0 builds) behind the fmi3* functions. The FMI
 * 3.0 state machine: Instantiated -> InitializationMode -> (fmi3ExitInitializationMode)
 * EventMode <-> ContinuousTimeMode -> Terminated; a call in the wrong mode fails with fmi3Error
 * and a logged message. Float64 variables are the model's Reals (value references 0..15), the
 * independent variable time has value reference 999, Int32 variables are its Integers (100..).
 * Every other function of the API refuses. Compiled against the FMI 3.0 headers fmpy ships. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"
#include "model.h"

enum Mode { INSTANTIATED, INITIALIZATION, EVENT, CONTINUOUS, STEP, TERMINATED };
#define TIME_VR 999

typedef struct {
    Model m; /* first: the models see a Model */
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
} Inst;

static fmi3Status fail(Inst *s, const char *fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (s && s->log) s->log(s->env, fmi3Error, "logStatusError", msg);
    return fmi3Error;
}

#define M(x) (1 << (x))
static int allowed(Inst *s, const char *fn, int modes) {
    if (!s) return 0;
    if (!(modes & M(s->m.mode))) {
        fail(s, "%s: not allowed in mode %d", fn, s->m.mode);
        return 0;
    }
    return 1;
}

const char *fmi3GetVersion(void) { return "3.0"; }

fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String cats[]) {
    (void)i; (void)on; (void)n; (void)cats;
    return fmi3OK;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
                                          fmi3Boolean logging, fmi3InstanceEnvironment env,
                                          fmi3LogMessageCallback log) {
    (void)res; (void)visible; (void)logging;
    if (token && strcmp(token, MODEL_GUID) != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "wrong instantiation token");
        return NULL;
    }
    Inst *s = calloc(1, sizeof(Inst));
    if (!s) return NULL;
    s->env = env;
    s->log = log;
    strncpy(s->m.name, name ? name : "", sizeof s->m.name - 1);
    s->m.type = fmi2ModelExchange;
    s->m.mode = INSTANTIATED;
    model_start(&s->m);
    return s;
}

fmi3Instance fmi3InstantiateCoSimulation() { return NULL; }
fmi3Instance fmi3InstantiateScheduledExecution() { return NULL; }

void fmi3FreeInstance(fmi3Instance i) { free(i); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean tolDef, fmi3Float64 tol, fmi3Float64 start,
                                       fmi3Boolean stopDef, fmi3Float64 stop) {
    Inst *s = i;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    if (!allowed(s, "fmi3EnterInitializationMode", M(INSTANTIATED))) return fmi3Error;
    s->m.time = start;
    s->m.mode = INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance i) {
    Inst *s = i;
    if (!allowed(s, "fmi3ExitInitializationMode", M(INITIALIZATION))) return fmi3Error;
    model_initialize(&s->m);
    model_calculate(&s->m);
    s->m.mode = EVENT;
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance i) {
    Inst *s = i;
    if (!allowed(s, "fmi3EnterEventMode", M(EVENT) | M(CONTINUOUS))) return fmi3Error;
    s->m.mode = EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance i) {
    Inst *s = i;
    if (!allowed(s, "fmi3Terminate", M(EVENT) | M(CONTINUOUS))) return fmi3Error;
    s->m.mode = TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance i) {
    Inst *s = i;
    Model *m = &s->m;
    memset(m->r, 0, sizeof m->r);
    memset(m->i, 0, sizeof m->i);
    m->flag = m->next_event_defined = 0;
    m->n_derivatives = m->n_steps = m->n_directional = 0;
    m->time = 0;
    m->mode = INSTANTIATED;
    model_start(m);
    return fmi3OK;
}

/* ------------------------------------------------------------------ values */

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
    Inst *s = i;
    if (nv != n) return fail(s, "fmi3GetFloat64: %zu values for %zu scalars", nv, n);
    model_calculate(&s->m);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] == TIME_VR) v[k] = s->m.time;
        else if (vr[k] < MAX_REALS) v[k] = s->m.r[vr[k]];
        else return fail(s, "fmi3GetFloat64: no Float64 with value reference %u", vr[k]);
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[],
                          size_t nv) {
    Inst *s = i;
    if (nv != n) return fail(s, "fmi3SetFloat64: %zu values for %zu scalars", nv, n);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= MAX_REALS) return fail(s, "fmi3SetFloat64: no settable Float64 with value reference %u", vr[k]);
        s->m.r[vr[k]] = v[k];
    }
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Int32 v[], size_t nv) {
    Inst *s = i;
    if (nv != n) return fail(s, "fmi3GetInt32: %zu values for %zu scalars", nv, n);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] < INTEGER_VR0 || vr[k] >= INTEGER_VR0 + MAX_INTEGERS)
            return fail(s, "fmi3GetInt32: no Int32 with value reference %u", vr[k]);
        v[k] = s->m.i[vr[k] - INTEGER_VR0];
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Int32 v[], size_t nv) {
    Inst *s = i;
    if (nv != n) return fail(s, "fmi3SetInt32: %zu values for %zu scalars", nv, n);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] < INTEGER_VR0 || vr[k] >= INTEGER_VR0 + MAX_INTEGERS)
            return fail(s, "fmi3SetInt32: no Int32 with value reference %u", vr[k]);
        s->m.i[vr[k] - INTEGER_VR0] = v[k];
    }
    return fmi3OK;
}

/* ------------------------------------------------------------------ Model Exchange */

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean *needed, fmi3Boolean *terminate,
                                    fmi3Boolean *nominals, fmi3Boolean *values, fmi3Boolean *defined,
                                    fmi3Float64 *next) {
    Inst *s = i;
    if (!allowed(s, "fmi3UpdateDiscreteStates", M(EVENT))) return fmi3Error;
    fmi2EventInfo info = {0};
    model_event(&s->m, &info);
    s->m.next_event_defined = s->m.next_event_defined ? 1 : 0;
    *needed = info.newDiscreteStatesNeeded != 0;
    *terminate = info.terminateSimulation != 0;
    *nominals = info.nominalsOfContinuousStatesChanged != 0;
    *values = info.valuesOfContinuousStatesChanged != 0;
    *defined = s->m.next_event_defined != 0;
    *next = s->m.next_event;
    return fmi3OK;
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) {
    Inst *s = i;
    if (!allowed(s, "fmi3EnterContinuousTimeMode", M(EVENT))) return fmi3Error;
    s->m.mode = CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean no_set_prior, fmi3Boolean *enter_event_mode,
                                       fmi3Boolean *terminate) {
    Inst *s = i;
    (void)no_set_prior;
    if (!allowed(s, "fmi3CompletedIntegratorStep", M(CONTINUOUS))) return fmi3Error;
    s->m.n_steps += 1;
    *enter_event_mode = false;
    *terminate = false;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 time) {
    Inst *s = i;
    if (!allowed(s, "fmi3SetTime", M(EVENT) | M(CONTINUOUS))) return fmi3Error;
    s->m.time = time;
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 x[], size_t nx) {
    Inst *s = i;
    if (!allowed(s, "fmi3SetContinuousStates", M(CONTINUOUS))) return fmi3Error;
    if ((int)nx != NX) return fail(s, "fmi3SetContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) s->m.r[STATE_VR[k]] = x[k];
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 dx[], size_t nx) {
    Inst *s = i;
    if (!allowed(s, "fmi3GetContinuousStateDerivatives", M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi3Error;
    if ((int)nx != NX) return fail(s, "fmi3GetContinuousStateDerivatives: %zu states, the model has %d", nx, NX);
    s->m.n_derivatives += 1;
    model_calculate(&s->m);
    for (int k = 0; k < NX; k++) dx[k] = s->m.r[DERIVATIVE_VR[k]];
    return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 z[], size_t nz) {
    Inst *s = i;
    if (!allowed(s, "fmi3GetEventIndicators", M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi3Error;
    if ((int)nz != NZ) return fail(s, "fmi3GetEventIndicators: %zu indicators, the model has %d", nz, NZ);
    if (NZ) model_event_indicators(&s->m, z);
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t nx) {
    Inst *s = i;
    if (!allowed(s, "fmi3GetContinuousStates", M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi3Error;
    if ((int)nx != NX) return fail(s, "fmi3GetContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) x[k] = s->m.r[STATE_VR[k]];
    return fmi3OK;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t nx) {
    Inst *s = i;
    if ((int)nx != NX) return fail(s, "fmi3GetNominalsOfContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) x[k] = 1.0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t *n) {
    (void)i;
    *n = (size_t)NX;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t *n) {
    (void)i;
    *n = (size_t)NZ;
    return fmi3OK;
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t n_unknown,
                                        const fmi3ValueReference knowns[], size_t n_known, const fmi3Float64 seed[],
                                        size_t n_seed, fmi3Float64 sensitivity[], size_t n_sensitivity) {
    Inst *s = i;
    if (!model_directional_derivative) return fail(s, "fmi3GetDirectionalDerivative: not provided");
    if (!allowed(s, "fmi3GetDirectionalDerivative", M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS))) return fmi3Error;
    /* scalars only: one seed per known, one sensitivity per unknown */
    if (n_seed != n_known || n_sensitivity != n_unknown)
        return fail(s, "fmi3GetDirectionalDerivative: %zu seeds for %zu knowns, %zu sensitivities for %zu unknowns",
                    n_seed, n_known, n_sensitivity, n_unknown);
    s->m.n_directional += 1;
    return model_directional_derivative(&s->m, unknowns, n_unknown, knowns, n_known, seed, sensitivity) == fmi2OK
               ? fmi3OK
               : fail(s, "fmi3GetDirectionalDerivative: a value reference that is no state or derivative");
}

/* what these FMUs do not do: every other function of the API, refusing */
#define REFUSE(name) fmi3Status name() { return fmi3Error; }
REFUSE(fmi3ActivateModelPartition) REFUSE(fmi3DeserializeFMUState) REFUSE(fmi3DoStep)
REFUSE(fmi3EnterConfigurationMode) REFUSE(fmi3EnterStepMode) REFUSE(fmi3EvaluateDiscreteStates)
REFUSE(fmi3ExitConfigurationMode) REFUSE(fmi3FreeFMUState) REFUSE(fmi3GetAdjointDerivative) REFUSE(fmi3GetClock)
REFUSE(fmi3GetFMUState) REFUSE(fmi3GetIntervalDecimal) REFUSE(fmi3GetIntervalFraction)
REFUSE(fmi3GetNumberOfVariableDependencies) REFUSE(fmi3GetOutputDerivatives) REFUSE(fmi3GetShiftDecimal)
REFUSE(fmi3GetShiftFraction) REFUSE(fmi3GetVariableDependencies) REFUSE(fmi3SerializeFMUState)
REFUSE(fmi3SerializedFMUStateSize) REFUSE(fmi3SetClock) REFUSE(fmi3SetFMUState) REFUSE(fmi3SetIntervalDecimal)
REFUSE(fmi3SetIntervalFraction) REFUSE(fmi3SetShiftDecimal) REFUSE(fmi3SetShiftFraction)
REFUSE(fmi3GetFloat32) REFUSE(fmi3SetFloat32) REFUSE(fmi3GetInt8) REFUSE(fmi3SetInt8) REFUSE(fmi3GetUInt8)
REFUSE(fmi3SetUInt8) REFUSE(fmi3GetInt16) REFUSE(fmi3SetInt16) REFUSE(fmi3GetUInt16) REFUSE(fmi3SetUInt16)
REFUSE(fmi3GetUInt32) REFUSE(fmi3SetUInt32) REFUSE(fmi3GetInt64) REFUSE(fmi3SetInt64) REFUSE(fmi3GetUInt64)
REFUSE(fmi3SetUInt64) REFUSE(fmi3GetBoolean) REFUSE(fmi3SetBoolean) REFUSE(fmi3GetString) REFUSE(fmi3SetString)
REFUSE(fmi3GetBinary) REFUSE(fmi3SetBinary)
