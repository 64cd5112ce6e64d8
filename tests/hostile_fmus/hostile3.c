/* A hostile FMI 3.0 FMU (Co-Simulation and Model Exchange) for the master's crash reports,
 * compiled by the tests against the FMI 3.0 headers fmpy ships (tests/hostile_fmus.py writes
 * its description and names the value references).
 *
 * It behaves: y = t + u (output; in Model Exchange t is the state x, der(x) = 1), until the
 * FMU's time reaches `trigger`; from then on the call `where` names does what `behaviour` says:
 *   behaviour: 0 keep going   1 segfault   2 abort()   3 exit(3)   4 hang (never returns)
 *   where:     0 fmi3DoStep   1 fmi3GetFloat64   2 fmi3GetContinuousStateDerivatives
 */
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmi3FunctionTypes.h"

enum { VR_TIME = 0, VR_Y = 1, VR_U = 2, VR_TRIGGER = 3, VR_BEHAVIOUR = 4, VR_WHERE = 5, VR_X = 6, VR_DER_X = 7 };
enum { IN_DO_STEP = 0, IN_GET_FLOAT64 = 1, IN_GET_DERIVATIVES = 2 };

typedef struct {
    double time, x, u, trigger;
    int behaviour, where;
} M;

static void misbehave(M *m, int where) {
    if (m->where != where || m->time < m->trigger) return;
    switch (m->behaviour) {
    case 1: raise(SIGSEGV); break;
    case 2: abort();
    case 3: exit(3);
    case 4: for (;;) sleep(1000);
    default: break;
    }
}

static M *instantiate(fmi3String token) {
    if (!token || strcmp(token, "{hostile3-0001}") != 0) return NULL;
    M *m = calloc(1, sizeof(M));
    if (m) m->trigger = 1e300;
    return m;
}

const char *fmi3GetVersion(void) { return "3.0"; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
        fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
        const fmi3ValueReference req[], size_t nreq, fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
        fmi3IntermediateUpdateCallback iu) {
    (void)name; (void)res; (void)visible; (void)loggingOn; (void)eventModeUsed; (void)earlyReturnAllowed;
    (void)req; (void)nreq; (void)env; (void)log; (void)iu;
    return instantiate(token);
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
        fmi3Boolean loggingOn, fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
    (void)name; (void)res; (void)visible; (void)loggingOn; (void)env; (void)log;
    return instantiate(token);
}

void fmi3FreeInstance(fmi3Instance i) { free(i); }
fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[]) {
    (void)i; (void)on; (void)n; (void)c; return fmi3OK;
}
fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean td, fmi3Float64 tol, fmi3Float64 start,
        fmi3Boolean sd, fmi3Float64 stop) {
    (void)td; (void)tol; (void)sd; (void)stop;
    M *m = i;
    m->time = start; m->x = start;
    return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3Reset(fmi3Instance i) { M *m = i; memset(m, 0, sizeof *m); m->trigger = 1e300; return fmi3OK; }

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSet, fmi3Boolean *event,
        fmi3Boolean *terminate, fmi3Boolean *early, fmi3Float64 *last) {
    (void)noSet;
    M *m = i;
    m->time = t;
    misbehave(m, IN_DO_STEP);
    m->time = t + h; m->x = t + h;
    *event = false; *terminate = false; *early = false; *last = t + h;
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
    M *m = i;
    if (nv != n) return fmi3Error;
    misbehave(m, IN_GET_FLOAT64);
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case VR_TIME: v[k] = m->time; break;
        case VR_Y: v[k] = m->x + m->u; break;
        case VR_U: v[k] = m->u; break;
        case VR_TRIGGER: v[k] = m->trigger; break;
        case VR_X: v[k] = m->x; break;
        case VR_DER_X: v[k] = 1.0; break;
        default: return fmi3Error;
        }
    }
    return fmi3OK;
}
fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[], size_t nv) {
    M *m = i;
    if (nv != n) return fmi3Error;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case VR_U: m->u = v[k]; break;
        case VR_TRIGGER: m->trigger = v[k]; break;
        default: return fmi3Error;
        }
    }
    return fmi3OK;
}
fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Int32 v[], size_t nv) {
    M *m = i;
    if (nv != n) return fmi3Error;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case VR_BEHAVIOUR: v[k] = m->behaviour; break;
        case VR_WHERE: v[k] = m->where; break;
        default: return fmi3Error;
        }
    }
    return fmi3OK;
}
fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Int32 v[], size_t nv) {
    M *m = i;
    if (nv != n) return fmi3Error;
    for (size_t k = 0; k < n; k++) {
        switch (vr[k]) {
        case VR_BEHAVIOUR: m->behaviour = v[k]; break;
        case VR_WHERE: m->where = v[k]; break;
        default: return fmi3Error;
        }
    }
    return fmi3OK;
}

/* Model Exchange: one state x (the time), no event indicators, no events */
fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 t) { ((M *)i)->time = t; return fmi3OK; }
fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 x[], size_t n) {
    if (n != 1) return fmi3Error;
    ((M *)i)->x = x[0]; return fmi3OK;
}
fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t n) {
    if (n != 1) return fmi3Error;
    x[0] = ((M *)i)->x; return fmi3OK;
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t n) {
    (void)i;
    if (n != 1) return fmi3Error;
    x[0] = 1.0; return fmi3OK;
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 dx[], size_t n) {
    M *m = i;
    if (n != 1) return fmi3Error;
    misbehave(m, IN_GET_DERIVATIVES);
    dx[0] = 1.0; return fmi3OK;
}
fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 z[], size_t n) { (void)i; (void)z; return n ? fmi3Error : fmi3OK; }
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t *n) { (void)i; *n = 1; return fmi3OK; }
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t *n) { (void)i; *n = 0; return fmi3OK; }
fmi3Status fmi3EnterEventMode(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean *needed, fmi3Boolean *terminate,
        fmi3Boolean *nominalsChanged, fmi3Boolean *valuesChanged, fmi3Boolean *nextDefined, fmi3Float64 *next) {
    (void)i;
    *needed = false; *terminate = false; *nominalsChanged = false; *valuesChanged = false;
    *nextDefined = false; *next = 0.0;
    return fmi3OK;
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean noSetPrior, fmi3Boolean *enter,
        fmi3Boolean *terminate) {
    (void)i; (void)noSetPrior;
    *enter = false; *terminate = false; return fmi3OK;
}

/* what this FMU does not do: every other function of the API, refusing */
#define REFUSE(name) fmi3Status name() { return fmi3Error; }
REFUSE(fmi3GetFloat32) REFUSE(fmi3SetFloat32) REFUSE(fmi3GetInt8) REFUSE(fmi3SetInt8) REFUSE(fmi3GetUInt8)
REFUSE(fmi3SetUInt8) REFUSE(fmi3GetInt16) REFUSE(fmi3SetInt16) REFUSE(fmi3GetUInt16) REFUSE(fmi3SetUInt16)
REFUSE(fmi3GetUInt32) REFUSE(fmi3SetUInt32) REFUSE(fmi3GetInt64) REFUSE(fmi3SetInt64) REFUSE(fmi3GetUInt64)
REFUSE(fmi3SetUInt64) REFUSE(fmi3GetBoolean) REFUSE(fmi3SetBoolean) REFUSE(fmi3GetString) REFUSE(fmi3SetString)
REFUSE(fmi3GetBinary) REFUSE(fmi3SetBinary)
REFUSE(fmi3ActivateModelPartition) REFUSE(fmi3DeserializeFMUState)
REFUSE(fmi3EnterConfigurationMode) REFUSE(fmi3EnterStepMode) REFUSE(fmi3EvaluateDiscreteStates)
REFUSE(fmi3ExitConfigurationMode) REFUSE(fmi3FreeFMUState) REFUSE(fmi3GetAdjointDerivative) REFUSE(fmi3GetClock)
REFUSE(fmi3GetDirectionalDerivative) REFUSE(fmi3GetFMUState) REFUSE(fmi3GetIntervalDecimal)
REFUSE(fmi3GetIntervalFraction) REFUSE(fmi3GetNumberOfVariableDependencies) REFUSE(fmi3GetOutputDerivatives)
REFUSE(fmi3GetShiftDecimal) REFUSE(fmi3GetShiftFraction) REFUSE(fmi3GetVariableDependencies)
REFUSE(fmi3SerializeFMUState) REFUSE(fmi3SerializedFMUStateSize) REFUSE(fmi3SetClock)
REFUSE(fmi3SetFMUState) REFUSE(fmi3SetIntervalDecimal) REFUSE(fmi3SetIntervalFraction) REFUSE(fmi3SetShiftDecimal)
REFUSE(fmi3SetShiftFraction)
void *fmi3InstantiateScheduledExecution() { return NULL; }
