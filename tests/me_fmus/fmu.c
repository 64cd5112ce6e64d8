/* The FMI 2.0 layer shared by the Model Exchange test FMUs (see model.h): every fmi2
 * function, the Model Exchange state machine (instantiated -> initialization -> event mode
 * <-> continuous-time mode -> terminated) and the value access. Calls in the wrong mode or
 * for the wrong interface fail with fmi2Error and a logged message, as the standard asks.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"

enum Mode { INSTANTIATED, INITIALIZATION, EVENT, CONTINUOUS, STEP, TERMINATED };

static fmi2Status fail(Model *m, const char *fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (m->cb.logger) m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "logStatusError", "%s", msg);
    return fmi2Error;
}

/* the call is allowed for an instance of this interface in one of these modes (a bit mask) */
static int allowed(Model *m, const char *fn, int me_only, int modes) {
    if (me_only && m->type != fmi2ModelExchange) {
        fail(m, "%s: not a Model Exchange instance", fn);
        return 0;
    }
    if (!(modes & (1 << m->mode))) {
        fail(m, "%s: not allowed in mode %d", fn, m->mode);
        return 0;
    }
    return 1;
}
#define M(x) (1 << (x))
#define ANY (M(INSTANTIATED) | M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(STEP) | M(TERMINATED))

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log;
    if (!cb || (type == fmi2CoSimulation && !model_do_step)) return NULL;
    if (guid && strcmp(guid, MODEL_GUID) != 0) {
        if (cb->logger) cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "wrong GUID %s", guid);
        return NULL;
    }
    Model *m = calloc(1, sizeof(Model));
    if (!m) return NULL;
    m->cb = *cb;
    strncpy(m->name, name ? name : "", sizeof m->name - 1);
    m->type = type;
    m->mode = INSTANTIATED;
    model_start(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)c; (void)on; (void)n; (void)cats;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop) {
    Model *m = c;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    if (!allowed(m, "fmi2SetupExperiment", 0, M(INSTANTIATED))) return fmi2Error;
    m->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Model *m = c;
    if (!allowed(m, "fmi2EnterInitializationMode", 0, M(INSTANTIATED))) return fmi2Error;
    m->mode = INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Model *m = c;
    if (!allowed(m, "fmi2ExitInitializationMode", 0, M(INITIALIZATION))) return fmi2Error;
    model_initialize(m);
    model_calculate(m);
    m->mode = m->type == fmi2ModelExchange ? EVENT : STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Model *m = c;
    if (!allowed(m, "fmi2Terminate", 0, M(EVENT) | M(CONTINUOUS) | M(STEP))) return fmi2Error;
    m->mode = TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Model *m = c;
    memset(m->r, 0, sizeof m->r);
    memset(m->i, 0, sizeof m->i);
    m->flag = m->next_event_defined = 0;
    m->n_derivatives = m->n_steps = m->n_directional = 0;
    m->time = 0;
    m->mode = INSTANTIATED;
    model_start(m);
    return fmi2OK;
}

/* ------------------------------------------------------------------ values */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Model *m = c;
    model_calculate(m);
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= MAX_REALS) return fail(m, "fmi2GetReal: no Real with value reference %u", vr[k]);
        v[k] = m->r[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= MAX_REALS) return fail(m, "fmi2SetReal: no Real with value reference %u", vr[k]);
        m->r[vr[k]] = v[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] < INTEGER_VR0 || vr[k] >= INTEGER_VR0 + MAX_INTEGERS)
            return fail(m, "fmi2GetInteger: no Integer with value reference %u", vr[k]);
        v[k] = m->i[vr[k] - INTEGER_VR0];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] < INTEGER_VR0 || vr[k] >= INTEGER_VR0 + MAX_INTEGERS)
            return fail(m, "fmi2SetInteger: no Integer with value reference %u", vr[k]);
        m->i[vr[k] - INTEGER_VR0] = v[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2GetBoolean: the model has no Boolean variables") : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2SetBoolean: the model has no Boolean variables") : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2GetString: the model has no String variables") : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)vr; (void)v;
    return n ? fail(c, "fmi2SetString: the model has no String variables") : fmi2OK;
}

/* ------------------------------------------------------------------ states and derivatives */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail(c, "no FMU state"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)s; (void)n;
    return fail(c, "no FMU state");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s; (void)b; (void)n;
    return fail(c, "no FMU state");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)s; (void)b; (void)n;
    return fail(c, "no FMU state");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[], size_t n_unknown,
                                        const fmi2ValueReference known[], size_t n_known,
                                        const fmi2Real dv_known[], fmi2Real dv_unknown[]) {
    Model *m = c;
    if (!model_directional_derivative) return fail(m, "fmi2GetDirectionalDerivative: not provided");
    if (!allowed(m, "fmi2GetDirectionalDerivative", 0, M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(STEP)))
        return fmi2Error;
    m->n_directional += 1;
    return model_directional_derivative(m, unknown, n_unknown, known, n_known, dv_known, dv_unknown);
}

/* ------------------------------------------------------------------ Model Exchange */

fmi2Status fmi2EnterEventMode(fmi2Component c) {
    Model *m = c;
    if (!allowed(m, "fmi2EnterEventMode", 1, M(EVENT) | M(CONTINUOUS))) return fmi2Error;
    m->mode = EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    Model *m = c;
    if (!allowed(m, "fmi2NewDiscreteStates", 1, M(EVENT))) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    model_event(m, info);
    m->next_event_defined = info->nextEventTimeDefined = m->next_event_defined ? fmi2True : fmi2False;
    info->nextEventTime = m->next_event;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    Model *m = c;
    if (!allowed(m, "fmi2EnterContinuousTimeMode", 1, M(EVENT))) return fmi2Error;
    m->mode = CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set_prior, fmi2Boolean *enter_event_mode,
                                       fmi2Boolean *terminate) {
    Model *m = c;
    (void)no_set_prior;
    if (!allowed(m, "fmi2CompletedIntegratorStep", 1, M(CONTINUOUS))) return fmi2Error;
    m->n_steps += 1;
    *enter_event_mode = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    Model *m = c;
    if (!allowed(m, "fmi2SetTime", 1, M(EVENT) | M(CONTINUOUS))) return fmi2Error;
    m->time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Model *m = c;
    if (!allowed(m, "fmi2SetContinuousStates", 1, M(EVENT) | M(CONTINUOUS))) return fmi2Error;
    if ((int)nx != NX) return fail(m, "fmi2SetContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) m->r[STATE_VR[k]] = x[k];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t nx) {
    Model *m = c;
    if (!allowed(m, "fmi2GetDerivatives", 1, M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi2Error;
    if ((int)nx != NX) return fail(m, "fmi2GetDerivatives: %zu states, the model has %d", nx, NX);
    m->n_derivatives += 1;
    model_calculate(m);
    for (int k = 0; k < NX; k++) dx[k] = m->r[DERIVATIVE_VR[k]];
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t nz) {
    Model *m = c;
    if (!allowed(m, "fmi2GetEventIndicators", 1, M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi2Error;
    if ((int)nz != NZ) return fail(m, "fmi2GetEventIndicators: %zu indicators, the model has %d", nz, NZ);
    if (NZ) model_event_indicators(m, z);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Model *m = c;
    if (!allowed(m, "fmi2GetContinuousStates", 1, M(INITIALIZATION) | M(EVENT) | M(CONTINUOUS) | M(TERMINATED)))
        return fmi2Error;
    if ((int)nx != NX) return fail(m, "fmi2GetContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) x[k] = m->r[STATE_VR[k]];
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Model *m = c;
    if ((int)nx != NX) return fail(m, "fmi2GetNominalsOfContinuousStates: %zu states, the model has %d", nx, NX);
    for (int k = 0; k < NX; k++) x[k] = 1.0;
    return fmi2OK;
}

/* ------------------------------------------------------------------ Co-Simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
    (void)vr; (void)order; (void)v;
    return n ? fail(c, "fmi2SetRealInputDerivatives: cannot interpolate inputs") : fmi2OK;
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
    (void)vr; (void)order; (void)v;
    return n ? fail(c, "fmi2GetRealOutputDerivatives: no output derivatives") : fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior) {
    Model *m = c;
    (void)no_set_prior;
    if (m->type != fmi2CoSimulation) return fail(m, "fmi2DoStep: not a Co-Simulation instance");
    if (!allowed(m, "fmi2DoStep", 0, M(STEP))) return fmi2Error;
    /* the master's communication point and the sum of the steps so far: equal but for rounding */
    if (fabs(t - m->time) > 1e-9 * (1 + fabs(t)))
        return fail(m, "fmi2DoStep: communication point %.17g, the FMU is at %.17g", t, m->time);
    m->time = t;
    return model_do_step(m, h);
}

fmi2Status fmi2CancelStep(fmi2Component c) { return fail(c, "fmi2CancelStep: steps never run asynchronously"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) {
    (void)k; (void)v;
    return fail(c, "fmi2GetStatus: no asynchronous steps");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Model *m = c;
    if (k != fmi2LastSuccessfulTime) return fail(m, "fmi2GetRealStatus: only fmi2LastSuccessfulTime");
    *v = m->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) {
    (void)k; (void)v;
    return fail(c, "fmi2GetIntegerStatus: no such status");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    (void)k; (void)v;
    return fail(c, "fmi2GetBooleanStatus: no such status");
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) {
    (void)k; (void)v;
    return fail(c, "fmi2GetStringStatus: no such status");
}
