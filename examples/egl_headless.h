/* egl_headless.h - a headless GL context for the examples and tests: EGL
   with no window, on an EGL device (a real GPU's driver) or Mesa's
   surfaceless platform (llvmpipe, software), whichever opens first.
   AMBS_EGL_PLATFORM=device|surfaceless|default forces one. Link -lEGL. */
#ifndef EGL_HEADLESS_H
#define EGL_HEADLESS_H

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct egl_headless {
    EGLDisplay display;
    EGLContext context;
    const char *platform; /* which one opened */
} egl_headless;

static inline int egl__has(const char *list, const char *name)
{
    size_t n = strlen(name);
    const char *p = list;
    while (p && (p = strstr(p, name)) != NULL) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0)) return 1;
        p += n;
    }
    return 0;
}

/* Makes a context current on an initialised display: GLES 3.0 when es, else
   GL 3.3 core. */
static inline int egl__context(egl_headless *e, int es)
{
    EGLint gl_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                        EGL_NONE};
    EGLint es_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    EGLint cfg_attr[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = NULL;
    EGLint n = 0;
    const char *ext = eglQueryString(e->display, EGL_EXTENSIONS);
    if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) return 0;
    if (!egl__has(ext, "EGL_KHR_no_config_context") &&
        (!eglChooseConfig(e->display, cfg_attr, &config, 1, &n) || n < 1))
        return 0;
    e->context = eglCreateContext(e->display, config, EGL_NO_CONTEXT, es ? es_attr : gl_attr);
    if (e->context == EGL_NO_CONTEXT) return 0;
    if (!eglMakeCurrent(e->display, EGL_NO_SURFACE, EGL_NO_SURFACE, e->context)) {
        eglDestroyContext(e->display, e->context);
        e->context = EGL_NO_CONTEXT;
        return 0;
    }
    return 1;
}

static inline int egl__try(egl_headless *e, EGLDisplay d, const char *platform, int es)
{
    EGLint major, minor;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) return 0;
    e->display = d;
    e->platform = platform;
    if (egl__context(e, es)) return 1;
    eglTerminate(d);
    e->display = EGL_NO_DISPLAY;
    return 0;
}

static inline void egl_headless_close(egl_headless *e)
{
    if (e->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(e->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (e->context != EGL_NO_CONTEXT) eglDestroyContext(e->display, e->context);
        eglTerminate(e->display);
    }
    e->display = EGL_NO_DISPLAY;
    e->context = EGL_NO_CONTEXT;
}

/* Opens a headless context; returns 0 (with a reason in err) if none. */
static inline int egl_headless_open(egl_headless *e, int es, char *err, size_t errlen)
{
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const char *force = getenv("AMBS_EGL_PLATFORM");
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    e->display = EGL_NO_DISPLAY;
    e->context = EGL_NO_CONTEXT;
    e->platform = NULL;
    if ((!force || !strcmp(force, "device")) && get_display && egl__has(client, "EGL_EXT_platform_device")) {
        PFNEGLQUERYDEVICESEXTPROC query =
            (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
        EGLDeviceEXT devices[16];
        EGLint n = 0, i;
        if (query && query(16, devices, &n))
            for (i = 0; i < n; ++i)
                if (egl__try(e, get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL), "device", es))
                    return 1;
    }
    if ((!force || !strcmp(force, "surfaceless")) && get_display &&
        egl__has(client, "EGL_MESA_platform_surfaceless") &&
        egl__try(e, get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL), "surfaceless", es))
        return 1;
    if ((!force || !strcmp(force, "default")) &&
        egl__try(e, eglGetDisplay(EGL_DEFAULT_DISPLAY), "default", es))
        return 1;
    snprintf(err, errlen, "no EGL display gave a %s context (client extensions: %s)",
             es ? "GLES 3.0" : "GL 3.3 core", client ? client : "none");
    return 0;
}

#endif /* EGL_HEADLESS_H */
