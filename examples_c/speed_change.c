/* The default scenario through the C ABI of libwheeltrack, using only
 * include/wheeltrack.h: the FMU's default experiment (WT_DEFAULT_STOP_TIME
 * in communication steps of WT_DEFAULT_STEP_SIZE), the speed input changed
 * from 120 km/h to 90 km/h halfway, every step written as CSV.
 *
 *   speed_change [OUT.csv]
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "wheeltrack.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, enum fmi2Status status, fmi2String category,
                   fmi2String format, ...) {
    (void)env;
    va_list args;
    va_start(args, format);
    fprintf(stderr, "[%s] %s (status %d): ", category, instance, (int)status);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}

#define CHECK(call)                                                                   \
    do {                                                                              \
        enum fmi2Status status_ = (call);                                             \
        if (status_ != fmi2OK) {                                                      \
            fprintf(stderr, "%s:%d: %s returned %d\n", __FILE__, __LINE__, #call, (int)status_); \
            goto fail;                                                                \
        }                                                                             \
    } while (0)

int main(int argc, char **argv) {
    const char *path = argc > 1 ? argv[1] : "speed_change.csv";
    const double stop = WT_DEFAULT_STOP_TIME, h = WT_DEFAULT_STEP_SIZE, new_speed = 90.0 / 3.6;
    const long steps = (long)(stop / h + 0.5);
    int result = EXIT_FAILURE;
    FILE *csv = NULL;
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = fmi2Instantiate("speed_change", fmi2CoSimulation, wheeltrack_guid(), NULL, &callbacks, fmi2False,
                                      fmi2False);
    if (c == NULL) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return EXIT_FAILURE;
    }
    csv = fopen(path, "w");
    if (csv == NULL) {
        perror(path);
        goto fail;
    }
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop));
    CHECK(fmi2EnterInitializationMode(c));
    CHECK(fmi2ExitInitializationMode(c));

    const fmi2ValueReference reals[] = {WT_VR_SPEED, WT_VR_WHEEL1_POSITION, WT_VR_WHEEL1_CONTACT_FORCE,
                                        WT_VR_WHEEL1_FORCE_RATIO, WT_VR_WHEEL2_CONTACT_FORCE,
                                        WT_VR_RAIL_OBSERVED_DISPLACEMENT};
    const fmi2ValueReference booleans[] = {WT_VR_WHEEL1_IN_CONTACT, WT_VR_WHEEL2_IN_CONTACT};
    const size_t n_reals = sizeof reals / sizeof reals[0], n_booleans = sizeof booleans / sizeof booleans[0];
    fmi2Real values[sizeof reals / sizeof reals[0]];
    fmi2Boolean flags[sizeof booleans / sizeof booleans[0]];
    fprintf(csv, "time,speed,wheel[1].position,wheel[1].contact_force,wheel[1].force_ratio,"
                 "wheel[2].contact_force,rail.observed_displacement,wheel[1].in_contact,wheel[2].in_contact\n");
    double peak = 0.0;
    for (long k = 0; k <= steps; k++) {
        double t = k * h;
        if (k > 0) {
            CHECK(fmi2DoStep(c, (k - 1) * h, h, fmi2True));
        }
        if (k == steps / 2) {
            CHECK(fmi2SetReal(c, &(fmi2ValueReference){WT_VR_SPEED}, 1, &new_speed));
        }
        CHECK(fmi2GetReal(c, reals, n_reals, values));
        CHECK(fmi2GetBoolean(c, booleans, n_booleans, flags));
        fprintf(csv, "%.17g", t);
        for (size_t i = 0; i < n_reals; i++) {
            fprintf(csv, ",%.17g", values[i]);
        }
        for (size_t i = 0; i < n_booleans; i++) {
            fprintf(csv, ",%d", flags[i]);
        }
        fputc('\n', csv);
        if (values[3] > peak) {
            peak = values[3];
        }
    }
    CHECK(fmi2Terminate(c));
    printf("speed_change: %ld steps to t = %g s, speed %g -> %g m/s at t = %g s, peak force ratio %.4f, wrote %s\n",
           steps, stop, 120.0 / 3.6, new_speed, (steps / 2) * h, peak, path);
    result = EXIT_SUCCESS;
fail:
    if (csv != NULL) {
        fclose(csv);
    }
    fmi2FreeInstance(c);
    return result;
}
