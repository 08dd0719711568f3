/* A scripted closed loop of two FMI 2.0 co-simulation FMUs (plant and controller), for comparing
 * the FMU binaries of different platforms bit for bit: the same program is compiled for each
 * platform (zig cc), loads that platform's libraries (natively, under wine or under qemu-user),
 * and prints a 64-bit FNV-1a hash over the bits of every value it passed between the FMUs, and the
 * final values as raw bits. Two platforms agree bit for bit iff they print the same text.
 *
 * The loop is scripted by a plain-text file (written by tests/test_platforms.py from the model
 * descriptions, so no value reference is hard-coded here):
 *   steps <n>                      number of communication steps
 *   h <seconds>                    communication step
 *   plant_int <vr> <value>         an Integer parameter of the plant, before initialization
 *   plant_real <vr> <value>        a Real parameter/input of the plant, before initialization
 *   controller_int <vr> <value>    (the same for the controller)
 *   controller_real <vr> <value>
 *   p2c <plant vr> <controller vr> a plant output to a controller input, each step
 *   c2p <controller vr> <plant vr> a controller output to a plant input, each step
 *   event <step> <plant vr> <controller vr> <value>
 *                                  from that step on, both inputs hold <value> (a thruster fault)
 *
 * usage: closed_loop <plant library> <plant guid> <controller library> <controller guid> <script>
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t l, const char *name) { return (void *)GetProcAddress(l, name); }
static unsigned long lib_error(void) { return (unsigned long)GetLastError(); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *name) { return dlsym(l, name); }
static unsigned long lib_error(void) { return 0; }
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef int fmi2Status; /* fmi2OK = 0 */

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *,
                                     fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

typedef struct {
    const char *name;
    fmi2Component c;
    Instantiate instantiate;
    SetupExperiment setup;
    Simple enter_init, exit_init, terminate;
    FreeInstance free_instance;
    SetReal set_real;
    GetReal get_real;
    SetInteger set_integer;
    DoStep do_step;
} Fmu;

static void logger(void *env, const char *instance, fmi2Status status, const char *category, const char *message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", instance, status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void die(const char *what, const char *detail) {
    fprintf(stderr, "closed_loop: %s: %s\n", what, detail);
    exit(2);
}

static void *need(lib_t l, const char *lib, const char *name) {
    void *f = lib_sym(l, name);
    if (!f) die(lib, name);
    return f;
}

static void load(Fmu *f, const char *name, const char *path) {
    lib_t l = lib_open(path);
    if (!l) {
#ifndef _WIN32
        die(path, dlerror());
#else
        char buf[64];
        snprintf(buf, sizeof buf, "LoadLibrary error %lu", lib_error());
        die(path, buf);
#endif
    }
    f->name = name;
    f->instantiate = (Instantiate)need(l, path, "fmi2Instantiate");
    f->setup = (SetupExperiment)need(l, path, "fmi2SetupExperiment");
    f->enter_init = (Simple)need(l, path, "fmi2EnterInitializationMode");
    f->exit_init = (Simple)need(l, path, "fmi2ExitInitializationMode");
    f->terminate = (Simple)need(l, path, "fmi2Terminate");
    f->free_instance = (FreeInstance)need(l, path, "fmi2FreeInstance");
    f->set_real = (SetReal)need(l, path, "fmi2SetReal");
    f->get_real = (GetReal)need(l, path, "fmi2GetReal");
    f->set_integer = (SetInteger)need(l, path, "fmi2SetInteger");
    f->do_step = (DoStep)need(l, path, "fmi2DoStep");
}

static void check(fmi2Status s, const Fmu *f, const char *call) {
    if (s != 0) {
        char buf[128];
        snprintf(buf, sizeof buf, "%s returned status %d", call, s);
        die(f->name, buf);
    }
}

#define MAX_LINKS 64
#define MAX_PARAMS 64
#define MAX_EVENTS 16

typedef struct { fmi2ValueReference from, to; } Link;
typedef struct { int to_plant; int is_int; fmi2ValueReference vr; double value; } Param;
typedef struct { long step; fmi2ValueReference plant_vr, controller_vr; double value; } Event;

static uint64_t hash = 1469598103934665603ull; /* FNV-1a offset basis */

static int trace = 0; /* CLOSED_LOOP_TRACE set: every passed value's bits to stderr, to find where two platforms part */

static void mix(double v) {
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    if (trace) fprintf(stderr, "%016llx\n", (unsigned long long)bits);
    for (int i = 0; i < 8; i++) {
        hash ^= (bits >> (8 * i)) & 0xff;
        hash *= 1099511628211ull;
    }
}

int main(int argc, char **argv) {
    if (argc != 6) die("usage", "closed_loop <plant lib> <plant guid> <controller lib> <controller guid> <script>");
    trace = getenv("CLOSED_LOOP_TRACE") != NULL;
    long steps = 0;
    double h = 0.0;
    Link p2c[MAX_LINKS], c2p[MAX_LINKS];
    Param params[MAX_PARAMS];
    Event events[MAX_EVENTS];
    int n_p2c = 0, n_c2p = 0, n_params = 0, n_events = 0;

    FILE *script = fopen(argv[5], "r");
    if (!script) die(argv[5], "cannot open");
    char key[32];
    while (fscanf(script, "%31s", key) == 1) {
        int ok;
        if (!strcmp(key, "steps")) ok = fscanf(script, "%ld", &steps) == 1;
        else if (!strcmp(key, "h")) ok = fscanf(script, "%lf", &h) == 1;
        else if (!strcmp(key, "p2c") && n_p2c < MAX_LINKS) {
            ok = fscanf(script, "%u %u", &p2c[n_p2c].from, &p2c[n_p2c].to) == 2;
            n_p2c++;
        } else if (!strcmp(key, "c2p") && n_c2p < MAX_LINKS) {
            ok = fscanf(script, "%u %u", &c2p[n_c2p].from, &c2p[n_c2p].to) == 2;
            n_c2p++;
        } else if (!strncmp(key, "plant_", 6) || !strncmp(key, "controller_", 11)) {
            if (n_params >= MAX_PARAMS) die(argv[5], "too many parameters");
            Param *p = &params[n_params++];
            p->to_plant = key[0] == 'p';
            p->is_int = strstr(key, "_int") != NULL;
            ok = fscanf(script, "%u %lf", &p->vr, &p->value) == 2;
        } else if (!strcmp(key, "event") && n_events < MAX_EVENTS) {
            Event *e = &events[n_events++];
            ok = fscanf(script, "%ld %u %u %lf", &e->step, &e->plant_vr, &e->controller_vr, &e->value) == 4;
        } else {
            die(argv[5], key);
        }
        if (!ok) die(argv[5], key);
    }
    fclose(script);
    if (steps <= 0 || h <= 0.0) die(argv[5], "steps and h must be positive");

    Fmu plant, controller;
    load(&plant, "plant", argv[1]);
    load(&controller, "controller", argv[3]);
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    plant.c = plant.instantiate("plant", 1, argv[2], "", &callbacks, 0, 0);
    if (!plant.c) die("plant", "fmi2Instantiate returned NULL");
    controller.c = controller.instantiate("controller", 1, argv[4], "", &callbacks, 0, 0);
    if (!controller.c) die("controller", "fmi2Instantiate returned NULL");
    double stop = h * (double)steps;
    Fmu *both[2] = {&plant, &controller};
    for (int k = 0; k < 2; k++) {
        check(both[k]->setup(both[k]->c, 0, 0.0, 0.0, 1, stop), both[k], "fmi2SetupExperiment");
        check(both[k]->enter_init(both[k]->c), both[k], "fmi2EnterInitializationMode");
    }
    for (int i = 0; i < n_params; i++) {
        Fmu *f = params[i].to_plant ? &plant : &controller;
        if (params[i].is_int) {
            fmi2Integer v = (fmi2Integer)params[i].value;
            check(f->set_integer(f->c, &params[i].vr, 1, &v), f, "fmi2SetInteger");
        } else {
            check(f->set_real(f->c, &params[i].vr, 1, &params[i].value), f, "fmi2SetReal");
        }
    }
    for (int k = 0; k < 2; k++) check(both[k]->exit_init(both[k]->c), both[k], "fmi2ExitInitializationMode");

    double values[MAX_LINKS];
    for (long step = 0; step < steps; step++) {
        double t = h * (double)step;
        for (int i = 0; i < n_events; i++) {
            if (events[i].step == step) {
                check(plant.set_real(plant.c, &events[i].plant_vr, 1, &events[i].value), &plant, "fmi2SetReal");
                check(controller.set_real(controller.c, &events[i].controller_vr, 1, &events[i].value), &controller,
                      "fmi2SetReal");
            }
        }
        /* plant -> controller -> plant, each step (the master's Gauss-Seidel order) */
        for (int i = 0; i < n_p2c; i++) {
            check(plant.get_real(plant.c, &p2c[i].from, 1, &values[i]), &plant, "fmi2GetReal");
            mix(values[i]);
            check(controller.set_real(controller.c, &p2c[i].to, 1, &values[i]), &controller, "fmi2SetReal");
        }
        check(controller.do_step(controller.c, t, h, 1), &controller, "fmi2DoStep");
        for (int i = 0; i < n_c2p; i++) {
            check(controller.get_real(controller.c, &c2p[i].from, 1, &values[i]), &controller, "fmi2GetReal");
            mix(values[i]);
            check(plant.set_real(plant.c, &c2p[i].to, 1, &values[i]), &plant, "fmi2SetReal");
        }
        check(plant.do_step(plant.c, t, h, 1), &plant, "fmi2DoStep");
    }

    printf("steps %ld\nhash %016llx\n", steps, (unsigned long long)hash);
    for (int i = 0; i < n_p2c; i++) {
        double v;
        uint64_t bits;
        check(plant.get_real(plant.c, &p2c[i].from, 1, &v), &plant, "fmi2GetReal");
        memcpy(&bits, &v, sizeof bits);
        /* bits for the comparison, %.17g for a reader */
        printf("plant vr %u bits %016llx value %.17g\n", p2c[i].from, (unsigned long long)bits, v);
    }
    for (int k = 0; k < 2; k++) {
        check(both[k]->terminate(both[k]->c), both[k], "fmi2Terminate");
        both[k]->free_instance(both[k]->c);
    }
    return 0;
}
