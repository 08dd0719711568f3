/* The fmi2CallbackLogger of the importer: format the printf-style message, pass it to Rust. */
#include <stdarg.h>
#include <stdio.h>

void odin_sim_log_sink(void *env, const char *instance, int status, const char *category, const char *message);

void odin_sim_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    char buffer[4096];
    va_list args;
    va_start(args, message);
    vsnprintf(buffer, sizeof buffer, message ? message : "", args);
    va_end(args);
    odin_sim_log_sink(env, instance, status, category, buffer);
}
