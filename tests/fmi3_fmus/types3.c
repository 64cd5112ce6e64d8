/* An FMI 3.0 Co-Simulation test FMU exercising every value type of FMI 3.0: per integer
 * width an input, its copy as output and the width's limits as outputs; Float32 (a copy and
 * 1/3 computed in single precision); Float64 y = k * u; Boolean (negated copy); String (copy);
 * Binary (the input's bytes reversed); an array arr[i] = (i + 1) * time + u; an array v sized
 * by the structural parameter n (2: the only size this binary has); the step that would pass
 * the parameter t_end sets terminateSimulation. Value references as in
 * tests/fmi3_fmus.py. Compiled against the FMI 3.0 headers fmpy ships. */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3FunctionTypes.h"

#define N_INT 8
#define MAX_BINARY 256

typedef struct {
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
    double time;
    int8_t i8; uint8_t u8; int16_t i16; uint16_t u16; int32_t i32; uint32_t u32; int64_t i64; uint64_t u64;
    float f32;
    double u, k, t_end;
    bool b;
    char *s;
    uint8_t bin[MAX_BINARY]; size_t bin_size;
    uint8_t bin_out[MAX_BINARY];
    uint64_t n;
    bool initialized;
} M;

static void say(M *m, fmi3Status st, const char *msg) {
    if (m->log) m->log(m->env, st, "logStatusError", msg);
}

static void defaults(M *m) {
    fmi3InstanceEnvironment env = m->env; fmi3LogMessageCallback log = m->log;
    free(m->s);
    memset(m, 0, sizeof(M));
    m->env = env; m->log = log;
    m->f32 = 0.1f; m->k = 2.0; m->t_end = 1e300; m->s = strdup("abc");
    m->bin[0] = 0x00; m->bin[1] = 0xff; m->bin[2] = 0x10; m->bin_size = 3;
    m->n = 2;
}
const char *fmi3GetVersion(void) { return "3.0"; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
        fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
        const fmi3ValueReference req[], size_t nreq, fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
        fmi3IntermediateUpdateCallback iu) {
    (void)name; (void)res; (void)visible; (void)loggingOn; (void)req; (void)nreq; (void)iu;
    if (strcmp(token, "{types3-0001}") != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "wrong instantiation token");
        return NULL;
    }
    if (eventModeUsed || earlyReturnAllowed) {
        if (log) log(env, fmi3Error, "logStatusError", "event mode and early return are not supported");
        return NULL;
    }
    M *m = calloc(1, sizeof(M));
    m->env = env; m->log = log;
    defaults(m);
    return m;
}

void fmi3FreeInstance(fmi3Instance i) { M *m = i; if (m) { free(m->s); free(m); } }
fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean td, fmi3Float64 tol, fmi3Float64 start,
        fmi3Boolean sd, fmi3Float64 stop) {
    (void)td; (void)tol; (void)sd; (void)stop;
    ((M *)i)->time = start; return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { ((M *)i)->initialized = true; return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance i) { (void)i; return fmi3OK; }
/* back to the start values, as after instantiation */
fmi3Status fmi3Reset(fmi3Instance i) { defaults(i); return fmi3OK; }
fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[]) {
    (void)i; (void)on; (void)n; (void)c; return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSet, fmi3Boolean *event,
        fmi3Boolean *terminate, fmi3Boolean *early, fmi3Float64 *last) {
    (void)noSet;
    M *m = i;
    *event = false; *early = false;
    if (t + h > m->t_end + 1e-12) {  /* the model ends the simulation at t_end */
        *terminate = true; *last = t; return fmi3OK;
    }
    m->time = t + h;
    *terminate = false; *last = t + h;
    return fmi3OK;
}

/* one getter/setter per type: vr in, vr out, vr min, vr max for the integers (10 + 4k) */
#define INT_ACCESS(T, CT, field, K, MIN, MAX) \
fmi3Status fmi3Get##T(fmi3Instance i, const fmi3ValueReference vr[], size_t n, CT v[], size_t nv) { \
    M *m = i; if (nv != n) { say(m, fmi3Error, "fmi3Get" #T ": nValues"); return fmi3Error; } \
    for (size_t j = 0; j < n; j++) switch (vr[j]) { \
        case 10 + 4 * K: case 11 + 4 * K: v[j] = m->field; break; \
        case 12 + 4 * K: v[j] = MIN; break; case 13 + 4 * K: v[j] = MAX; break; \
        default: if (K == 7 && vr[j] == 110) { v[j] = (CT)m->n; break; } \
            say(m, fmi3Error, "fmi3Get" #T ": bad value reference"); return fmi3Error; } \
    return fmi3OK; } \
fmi3Status fmi3Set##T(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const CT v[], size_t nv) { \
    M *m = i; if (nv != n) { say(m, fmi3Error, "fmi3Set" #T ": nValues"); return fmi3Error; } \
    for (size_t j = 0; j < n; j++) { \
        if (vr[j] == 10 + 4 * K) m->field = v[j]; \
        else if (K == 7 && vr[j] == 110) { if (v[j] != 2) { say(m, fmi3Error, "n must be 2"); return fmi3Error; } } \
        else { say(m, fmi3Error, "fmi3Set" #T ": bad value reference"); return fmi3Error; } } \
    return fmi3OK; }

INT_ACCESS(Int8, fmi3Int8, i8, 0, INT8_MIN, INT8_MAX)
INT_ACCESS(UInt8, fmi3UInt8, u8, 1, 0, UINT8_MAX)
INT_ACCESS(Int16, fmi3Int16, i16, 2, INT16_MIN, INT16_MAX)
INT_ACCESS(UInt16, fmi3UInt16, u16, 3, 0, UINT16_MAX)
INT_ACCESS(Int32, fmi3Int32, i32, 4, INT32_MIN, INT32_MAX)
INT_ACCESS(UInt32, fmi3UInt32, u32, 5, 0, UINT32_MAX)
INT_ACCESS(Int64, fmi3Int64, i64, 6, INT64_MIN, INT64_MAX)
INT_ACCESS(UInt64, fmi3UInt64, u64, 7, 0, UINT64_MAX)

fmi3Status fmi3GetFloat32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float32 v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) switch (vr[j]) {
        case 50: case 51: v[j] = m->f32; break;
        case 52: { volatile float one = 1.0f, three = 3.0f; v[j] = one / three; break; }
        default: say(m, fmi3Error, "fmi3GetFloat32: bad value reference"); return fmi3Error; }
    return fmi3OK;
}
fmi3Status fmi3SetFloat32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float32 v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) {
        if (vr[j] == 50) m->f32 = v[j];
        else { say(m, fmi3Error, "fmi3SetFloat32: bad value reference"); return fmi3Error; } }
    return fmi3OK;
}

/* Float64: time 0, u 60, k 61, y 62, arr 100 (3 values), v 111 (n values) */
fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
    M *m = i; size_t at = 0;
    for (size_t j = 0; j < n; j++) {
        size_t count = vr[j] == 100 ? 3 : vr[j] == 111 ? (size_t)m->n : 1;
        if (at + count > nv) { say(m, fmi3Error, "fmi3GetFloat64: nValues too small"); return fmi3Error; }
        switch (vr[j]) {
            case 0: v[at] = m->time; break;
            case 60: v[at] = m->u; break;
            case 61: v[at] = m->k; break;
            case 63: v[at] = m->t_end; break;
            case 62: v[at] = m->k * m->u; break;
            case 100: for (size_t e = 0; e < 3; e++) v[at + e] = (double)(e + 1) * m->time + m->u; break;
            case 111: for (size_t e = 0; e < m->n; e++) v[at + e] = 10.0 * (double)(e + 1); break;
            default: say(m, fmi3Error, "fmi3GetFloat64: bad value reference"); return fmi3Error;
        }
        at += count;
    }
    if (at != nv) { say(m, fmi3Error, "fmi3GetFloat64: nValues"); return fmi3Error; }
    return fmi3OK;
}
fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[], size_t nv) {
    M *m = i; if (nv != n) { say(m, fmi3Error, "fmi3SetFloat64: nValues"); return fmi3Error; }
    for (size_t j = 0; j < n; j++) {
        if (vr[j] == 60) m->u = v[j];
        else if (vr[j] == 61 && !m->initialized) m->k = v[j];
        else if (vr[j] == 63 && !m->initialized) m->t_end = v[j];
        else { say(m, fmi3Error, "fmi3SetFloat64: bad value reference"); return fmi3Error; } }
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Boolean v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) switch (vr[j]) {
        case 70: v[j] = m->b; break; case 71: v[j] = !m->b; break;
        default: say(m, fmi3Error, "fmi3GetBoolean: bad value reference"); return fmi3Error; }
    return fmi3OK;
}
fmi3Status fmi3SetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Boolean v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) {
        if (vr[j] == 70) m->b = v[j];
        else { say(m, fmi3Error, "fmi3SetBoolean: bad value reference"); return fmi3Error; } }
    return fmi3OK;
}

fmi3Status fmi3GetString(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3String v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) switch (vr[j]) {
        case 80: case 81: v[j] = m->s; break;
        default: say(m, fmi3Error, "fmi3GetString: bad value reference"); return fmi3Error; }
    return fmi3OK;
}
fmi3Status fmi3SetString(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3String v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) {
        if (vr[j] == 80 && v[j]) { free(m->s); m->s = strdup(v[j]); }
        else { say(m, fmi3Error, "fmi3SetString: bad value reference"); return fmi3Error; } }
    return fmi3OK;
}

fmi3Status fmi3GetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, size_t sizes[], fmi3Binary v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) switch (vr[j]) {
        case 90: sizes[j] = m->bin_size; v[j] = m->bin; break;
        case 91:
            for (size_t e = 0; e < m->bin_size; e++) m->bin_out[e] = m->bin[m->bin_size - 1 - e];
            sizes[j] = m->bin_size; v[j] = m->bin_out; break;
        /* hostile answers (declared only by the huge_binary / null_binary variants) */
        case 92: sizes[j] = (size_t)1 << 40; v[j] = m->bin; break;
        case 93: sizes[j] = 4; v[j] = NULL; break;
        default: say(m, fmi3Error, "fmi3GetBinary: bad value reference"); return fmi3Error; }
    return fmi3OK;
}
fmi3Status fmi3SetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const size_t sizes[], const fmi3Binary v[], size_t nv) {
    M *m = i; if (nv != n) return fmi3Error;
    for (size_t j = 0; j < n; j++) {
        if (vr[j] == 90 && sizes[j] <= MAX_BINARY) { memcpy(m->bin, v[j], sizes[j]); m->bin_size = sizes[j]; }
        else { say(m, fmi3Error, "fmi3SetBinary: bad value reference or too long"); return fmi3Error; } }
    return fmi3OK;
}

/* what this FMU does not do: every other function of the API, refusing */
#define REFUSE(name) fmi3Status name() { return fmi3Error; }
REFUSE(fmi3ActivateModelPartition) REFUSE(fmi3CompletedIntegratorStep) REFUSE(fmi3DeserializeFMUState)
REFUSE(fmi3EnterConfigurationMode) REFUSE(fmi3EnterContinuousTimeMode) REFUSE(fmi3EnterEventMode)
REFUSE(fmi3EnterStepMode) REFUSE(fmi3EvaluateDiscreteStates) REFUSE(fmi3ExitConfigurationMode)
REFUSE(fmi3FreeFMUState) REFUSE(fmi3GetAdjointDerivative) REFUSE(fmi3GetClock)
REFUSE(fmi3GetContinuousStateDerivatives) REFUSE(fmi3GetContinuousStates) REFUSE(fmi3GetDirectionalDerivative)
REFUSE(fmi3GetEventIndicators) REFUSE(fmi3GetFMUState) REFUSE(fmi3GetIntervalDecimal)
REFUSE(fmi3GetIntervalFraction) REFUSE(fmi3GetNominalsOfContinuousStates) REFUSE(fmi3GetNumberOfContinuousStates)
REFUSE(fmi3GetNumberOfEventIndicators) REFUSE(fmi3GetNumberOfVariableDependencies) REFUSE(fmi3GetOutputDerivatives)
REFUSE(fmi3GetShiftDecimal) REFUSE(fmi3GetShiftFraction) REFUSE(fmi3GetVariableDependencies)
REFUSE(fmi3SerializeFMUState) REFUSE(fmi3SerializedFMUStateSize) REFUSE(fmi3SetClock)
REFUSE(fmi3SetContinuousStates) REFUSE(fmi3SetFMUState) REFUSE(fmi3SetIntervalDecimal)
REFUSE(fmi3SetIntervalFraction) REFUSE(fmi3SetShiftDecimal) REFUSE(fmi3SetShiftFraction) REFUSE(fmi3SetTime)
REFUSE(fmi3UpdateDiscreteStates)
void *fmi3InstantiateModelExchange() { return NULL; }
void *fmi3InstantiateScheduledExecution() { return NULL; }
