/* A real variadic fmi2CallbackLogger for the Rust tests: it formats the
 * message with vsnprintf, as an importer does, and hands the result to a
 * non-variadic sink written in Rust. Compiled with gcc by tests/fmi_support. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*wt_sink)(void *context, const char *instance, int status, const char *category, const char *message);

typedef struct {
    wt_sink sink;
    void *context;
} wt_capture_env;

void wt_capture_logger(void *environment, const char *instance, int status, const char *category,
                       const char *format, ...) {
    char text[16384];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    wt_capture_env *env = (wt_capture_env *)environment;
    if (env != NULL && env->sink != NULL) {
        env->sink(env->context, instance, status, category, text);
    }
}
