/* scene_rtc: the scene's triangles in one Embree BVH (docs/physics.md §5.8).
 *
 * Embree holds float vertices relative to a scene origin; every hit it
 * reports goes through a filter that recomputes the intersection in double
 * against the scene's own vertices, rejects hits at t <= tmin (the surface a
 * segment starts on) or beyond tmax, and keeps the nearest in double, ties
 * to the lower triangle index.  So the answer is the double-precision one,
 * and it does not depend on threads or on the BVH's layout beyond exact
 * float ties. */
#include "scene_int.h"

#include <math.h>
#include <stdio.h>

static void on_error(void *user, enum RTCError code, const char *str)
{
    struct scene *s = user;
    if (s->rtc_failed) return; /* the first error is the one to report */
    s->rtc_failed = 1;
    err_set(&s->rtc_err, "Embree: %s (error %d)", str ? str : "unknown error", (int)code);
}

struct query {
    struct RTCIntersectContext ctx; /* first: Embree passes its address back */
    const struct scene *s;
    vec3 org, dir;
    double tmin, tmax;
    int best;
    double best_t;
};

/* The primitive of hit i of a packet of N: Embree's C++ helper RTCHitN_primID,
 * which C does not get (SOA layout Ng_x Ng_y Ng_z u v primID ...). */
static int hit_prim(const struct RTCHitN *hit, unsigned N, unsigned i)
{
    return (int)((const unsigned *)hit)[5 * N + i];
}

static void filter(const struct RTCFilterFunctionNArguments *args)
{
    struct query *q = (struct query *)args->context;
    for (unsigned i = 0; i < args->N; i++) {
        if (args->valid[i] == 0) continue;
        int k = hit_prim(args->hit, args->N, i);
        double t;
        if (!tris_ray(&q->s->tr, k, q->org, q->dir, TRIS_EDGE_TOL, &t) || !(t > q->tmin) ||
            t > q->tmax) {
            args->valid[i] = 0;
            continue;
        }
        if (q->best < 0 || t < q->best_t || (t == q->best_t && k < q->best)) {
            q->best = k;
            q->best_t = t;
        }
    }
}

int rtc_build(struct scene *s, struct err *e)
{
    const struct tris *tr = &s->tr;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < tr->nv; i++)
        for (int j = 0; j < 3; j++) {
            lo[j] = fmin(lo[j], tr->v[i][j]);
            hi[j] = fmax(hi[j], tr->v[i][j]);
        }
    for (int j = 0; j < 3; j++)
        s->origin[j] = tr->nv ? 0.5 * (lo[j] + hi[j]) : 0;
    if (tr->nt == 0) return 0;
    s->dev = rtcNewDevice("verbose=0");
    if (!s->dev)
        return err_set(e, "%s: Embree: cannot create a device (error %d)", s->path,
                       (int)rtcGetDeviceError(NULL));
    rtcSetDeviceErrorFunction(s->dev, on_error, s);
    s->rtc = rtcNewScene(s->dev);
    rtcSetSceneFlags(s->rtc, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(s->rtc, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry g = rtcNewGeometry(s->dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), (size_t)tr->nv);
    unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                           3 * sizeof(unsigned), (size_t)tr->nt);
    if (vb && ib) {
        for (int i = 0; i < tr->nv; i++)
            for (int j = 0; j < 3; j++)
                vb[3 * i + j] = (float)(tr->v[i][j] - s->origin[j]);
        for (int t = 0; t < tr->nt; t++)
            for (int j = 0; j < 3; j++)
                ib[3 * t + j] = (unsigned)tr->t[t][j];
    }
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    rtcSetGeometryIntersectFilterFunction(g, filter);
    rtcCommitGeometry(g);
    rtcAttachGeometry(s->rtc, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(s->rtc);
    if (s->rtc_failed || !vb || !ib) {
        if (!s->rtc_failed) err_set(&s->rtc_err, "Embree: cannot allocate the buffers");
        return err_set(e, "%s: %s", s->path, s->rtc_err.msg);
    }
    return 0;
}

void rtc_release(struct scene *s)
{
    if (s->rtc) rtcReleaseScene(s->rtc);
    if (s->dev) rtcReleaseDevice(s->dev);
    s->rtc = NULL;
    s->dev = NULL;
}

int rtc_first(const struct scene *s, vec3 org, vec3 dir, double tmin, double tmax, double *t)
{
    if (!s->rtc) return -1;
    struct query q;
    rtcInitIntersectContext(&q.ctx);
    q.s = s;
    q.org = org;
    q.dir = dir;
    q.tmin = tmin;
    q.tmax = tmax;
    q.best = -1;
    q.best_t = INFINITY;
    /* Embree's float t may be off by ~1e-7 of the coordinates: widen its
     * range and let the filter decide in double. */
    vec3 rel = v3(org.x - s->origin[0], org.y - s->origin[1], org.z - s->origin[2]);
    double slack = 1e-5 * (1 + v3_norm(rel) + (isfinite(tmax) ? tmax : 0));
    struct RTCRayHit rh;
    rh.ray.org_x = (float)rel.x;
    rh.ray.org_y = (float)rel.y;
    rh.ray.org_z = (float)rel.z;
    rh.ray.dir_x = (float)dir.x;
    rh.ray.dir_y = (float)dir.y;
    rh.ray.dir_z = (float)dir.z;
    rh.ray.tnear = (float)fmax(0, tmin - slack);
    rh.ray.tfar = isfinite(tmax) ? (float)(tmax + slack) : INFINITY;
    rh.ray.time = 0;
    rh.ray.mask = 0xffffffffu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s->rtc, &q.ctx, &rh);
    if (q.best >= 0) *t = q.best_t;
    return q.best;
}
