/* A minimal FMI 2.0 Co-Simulation importer for WheelTrack.fmu, written
 * against the official FMI 2.0 headers only (fmi2Functions.h, as shipped in
 * fmpy's c-code folder): unzip the FMU into a temporary folder, read GUID,
 * default experiment and value references from modelDescription.xml, dlopen
 * binaries/linux64/WheelTrack.so, co-simulate the default experiment with
 * CSV output, and roll back half of it through a serialized FMU state to
 * check that the replay is identical.
 *
 *   fmu_import WheelTrack.fmu [OUT.csv]
 */
#define _POSIX_C_SOURCE 200809L

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

typedef struct {
    fmi2GetVersionTYPE *GetVersion;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2GetRealTYPE *GetReal;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2DoStepTYPE *DoStep;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
} Api;

static int load(void *library, const char *name, void *slot, size_t size) {
    void *symbol = dlsym(library, name);
    if (symbol == NULL) {
        fprintf(stderr, "fmu_import: %s is not exported: %s\n", name, dlerror());
        return 0;
    }
    /* POSIX guarantees that a data pointer from dlsym converts to a function pointer. */
    memcpy(slot, &symbol, size);
    return 1;
}

#define LOAD(api, lib, name) load((lib), "fmi2" #name, (void *)&(api)->name, sizeof (api)->name)

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String format, ...) {
    (void)env;
    va_list args;
    va_start(args, format);
    fprintf(stderr, "[%s] %s (status %d): ", category, instance, (int)status);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        perror(path);
        return NULL;
    }
    char *text = NULL;
    if (fseek(f, 0, SEEK_END) == 0) {
        long n = ftell(f);
        if (n >= 0 && fseek(f, 0, SEEK_SET) == 0) {
            text = malloc((size_t)n + 1);
            if (text != NULL && fread(text, 1, (size_t)n, f) == (size_t)n) {
                text[n] = '\0';
            } else {
                free(text);
                text = NULL;
            }
        }
    }
    fclose(f);
    return text;
}

/* The value of attribute `key` in the first element after `from`, copied into out. */
static int attribute(const char *from, const char *key, char *out, size_t size) {
    char pattern[64];
    snprintf(pattern, sizeof pattern, " %s=\"", key);
    const char *end_of_tag = strchr(from, '>');
    const char *at = strstr(from, pattern);
    if (at == NULL || (end_of_tag != NULL && at > end_of_tag)) {
        return 0;
    }
    at += strlen(pattern);
    const char *close = strchr(at, '"');
    if (close == NULL || (size_t)(close - at) >= size) {
        return 0;
    }
    memcpy(out, at, (size_t)(close - at));
    out[close - at] = '\0';
    return 1;
}

static int value_reference(const char *xml, const char *name, fmi2ValueReference *vr) {
    char pattern[128], text[32];
    snprintf(pattern, sizeof pattern, "<ScalarVariable name=\"%s\"", name);
    const char *at = strstr(xml, pattern);
    if (at == NULL || !attribute(at, "valueReference", text, sizeof text)) {
        fprintf(stderr, "fmu_import: no variable %s in modelDescription.xml\n", name);
        return 0;
    }
    *vr = (fmi2ValueReference)strtoul(text, NULL, 10);
    return 1;
}

static int shell_safe(const char *s) {
    return strchr(s, '\'') == NULL;
}

#define CHECK(call)                                                                            \
    do {                                                                                       \
        fmi2Status status_ = (call);                                                           \
        if (status_ != fmi2OK) {                                                               \
            fprintf(stderr, "%s:%d: %s returned %d\n", __FILE__, __LINE__, #call, (int)status_); \
            goto done;                                                                         \
        }                                                                                      \
    } while (0)

enum { N_OUT = 4 };

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s WheelTrack.fmu [OUT.csv]\n", argv[0]);
        return EXIT_FAILURE;
    }
    const char *fmu = argv[1], *csv_path = argc > 2 ? argv[2] : "fmu_import.csv";
    int result = EXIT_FAILURE;
    char dir[] = "/tmp/wheeltrack-fmu-XXXXXX";
    char command[4096], path[4096], resources[4200], guid[64], text[64];
    char *xml = NULL;
    void *library = NULL;
    fmi2Component c = NULL;
    fmi2FMUstate half = NULL, copy = NULL;
    fmi2Byte *blob = NULL;
    FILE *csv = NULL;
    Api api;
    memset(&api, 0, sizeof api);

    if (mkdtemp(dir) == NULL || !shell_safe(fmu)) {
        perror("mkdtemp");
        return EXIT_FAILURE;
    }
    snprintf(command, sizeof command, "unzip -q -o '%s' -d '%s' || python3 -m zipfile -e '%s' '%s'", fmu, dir, fmu, dir);
    if (system(command) != 0) {
        fprintf(stderr, "fmu_import: cannot unzip %s\n", fmu);
        goto done;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    xml = read_file(path);
    if (xml == NULL) {
        goto done;
    }
    const char *root = strstr(xml, "<fmiModelDescription");
    const char *experiment = strstr(xml, "<DefaultExperiment");
    if (root == NULL || experiment == NULL || !attribute(root, "guid", guid, sizeof guid)) {
        fprintf(stderr, "fmu_import: modelDescription.xml lacks the GUID or the default experiment\n");
        goto done;
    }
    double stop = 0.0, h = 0.0;
    if (attribute(experiment, "stopTime", text, sizeof text)) {
        stop = strtod(text, NULL);
    }
    if (attribute(experiment, "stepSize", text, sizeof text)) {
        h = strtod(text, NULL);
    }
    if (!(stop > 0.0 && h > 0.0)) {
        fprintf(stderr, "fmu_import: the default experiment has no stopTime or stepSize\n");
        goto done;
    }
    const char *names[N_OUT] = {"wheel[1].contact_force", "wheel[2].contact_force", "wheel[1].force_ratio",
                                "rail.observed_displacement"};
    fmi2ValueReference out_vr[N_OUT], contact_vr;
    for (int i = 0; i < N_OUT; i++) {
        if (!value_reference(xml, names[i], &out_vr[i])) {
            goto done;
        }
    }
    if (!value_reference(xml, "wheel[1].in_contact", &contact_vr)) {
        goto done;
    }

    snprintf(path, sizeof path, "%s/binaries/linux64/WheelTrack.so", dir);
    library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (library == NULL) {
        fprintf(stderr, "fmu_import: %s\n", dlerror());
        goto done;
    }
    if (!(LOAD(&api, library, GetVersion) && LOAD(&api, library, GetTypesPlatform) && LOAD(&api, library, Instantiate) &&
          LOAD(&api, library, FreeInstance) && LOAD(&api, library, SetupExperiment) &&
          LOAD(&api, library, EnterInitializationMode) && LOAD(&api, library, ExitInitializationMode) &&
          LOAD(&api, library, Terminate) && LOAD(&api, library, GetReal) && LOAD(&api, library, GetBoolean) &&
          LOAD(&api, library, DoStep) && LOAD(&api, library, GetFMUstate) && LOAD(&api, library, SetFMUstate) &&
          LOAD(&api, library, FreeFMUstate) && LOAD(&api, library, SerializedFMUstateSize) &&
          LOAD(&api, library, SerializeFMUstate) && LOAD(&api, library, DeSerializeFMUstate))) {
        goto done;
    }
    if (strcmp(api.GetVersion(), fmi2Version) != 0 || strcmp(api.GetTypesPlatform(), fmi2TypesPlatform) != 0) {
        fprintf(stderr, "fmu_import: version %s, types platform %s\n", api.GetVersion(), api.GetTypesPlatform());
        goto done;
    }

    const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    c = api.Instantiate("fmu_import", fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (c == NULL) {
        fprintf(stderr, "fmu_import: fmi2Instantiate failed\n");
        goto done;
    }
    CHECK(api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop));
    CHECK(api.EnterInitializationMode(c));
    CHECK(api.ExitInitializationMode(c));

    csv = fopen(csv_path, "w");
    if (csv == NULL) {
        perror(csv_path);
        goto done;
    }
    fprintf(csv, "time,%s,%s,%s,%s,wheel[1].in_contact\n", names[0], names[1], names[2], names[3]);
    const long steps = (long)(stop / h + 0.5), middle = steps / 2;
    fmi2Real values[N_OUT], final_values[N_OUT];
    fmi2Boolean in_contact = fmi2True;
    long losses = 0;
    for (long k = 0; k <= steps; k++) {
        if (k > 0) {
            CHECK(api.DoStep(c, (k - 1) * h, h, fmi2False));
        }
        if (k == middle) {
            CHECK(api.GetFMUstate(c, &half));
        }
        fmi2Boolean was = in_contact;
        CHECK(api.GetReal(c, out_vr, N_OUT, values));
        CHECK(api.GetBoolean(c, &contact_vr, 1, &in_contact));
        losses += (was && !in_contact);
        fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", k * h, values[0], values[1], values[2], values[3],
                in_contact);
    }
    memcpy(final_values, values, sizeof values);

    /* Roll back to the middle through a serialized copy of the state, replay, compare. */
    size_t size = 0;
    CHECK(api.SerializedFMUstateSize(c, half, &size));
    blob = malloc(size);
    if (blob == NULL) {
        goto done;
    }
    CHECK(api.SerializeFMUstate(c, half, blob, size));
    CHECK(api.DeSerializeFMUstate(c, blob, size, &copy));
    CHECK(api.SetFMUstate(c, copy));
    for (long k = middle + 1; k <= steps; k++) {
        CHECK(api.DoStep(c, (k - 1) * h, h, fmi2False));
    }
    CHECK(api.GetReal(c, out_vr, N_OUT, values));
    if (memcmp(values, final_values, sizeof values) != 0) {
        fprintf(stderr, "fmu_import: the replay from the serialized state differs\n");
        goto done;
    }
    CHECK(api.Terminate(c));
    printf("fmu_import: %s GUID %s, %ld steps of %g s, wheel[1] lost contact %ld times, final F1 = %.1f N; "
           "replay from t = %g s identical; wrote %s\n",
           fmu, guid, steps, h, losses, final_values[0], middle * h, csv_path);
    result = EXIT_SUCCESS;
done:
    if (csv != NULL) {
        fclose(csv);
    }
    if (c != NULL) {
        if (half != NULL) {
            api.FreeFMUstate(c, &half);
        }
        if (copy != NULL) {
            api.FreeFMUstate(c, &copy);
        }
        api.FreeInstance(c);
    }
    if (library != NULL) {
        dlclose(library);
    }
    free(blob);
    free(xml);
    if (shell_safe(dir)) {
        snprintf(command, sizeof command, "rm -rf '%s'", dir);
        if (system(command) != 0) {
            fprintf(stderr, "fmu_import: could not remove %s\n", dir);
        }
    }
    return result;
}
