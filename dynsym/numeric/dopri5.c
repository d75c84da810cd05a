/* Dormand-Prince 5(4), entirely in C: the coefficients, step-size control and quartic
 * dense output of scipy.integrate.RK45 (Hairer, Norsett & Wanner, Solving ODE I, II.4;
 * Shampine 1986 for the dense output), so both take the same steps.
 * Linked with (or appended to) a generated unit that defines dynsym_n (the state's
 * size), dynsym_event_count, dynsym_rhs and dynsym_events: compiled once, it serves every
 * model (the compile cache keeps its object). Status: 0 reached t_end, 1 stopped by a terminal event, -1 step size
 * too small, -2 too many steps, -3 the state is not finite. The state reached at
 * *t_reached is left in y_end. A progress callback (or NULL) is called with the time
 * reached about progress_reports times, after the steps that pass a share of the output
 * times: it observes the integration and never changes a step. */
#include <float.h>
#include <math.h>
#include <string.h>

extern const int dynsym_n, dynsym_event_count;
void dynsym_rhs(double t, const double *y, const double *p, double *dy);
void dynsym_events(double t, const double *y, const double *p, double *g);

#define DP_N dynsym_n
#define DP_EVENTS dynsym_event_count
#define DP_SAFETY 0.9
#define DP_MIN_FACTOR 0.2
#define DP_MAX_FACTOR 10.0
#define DP_EVENT_ARRAY (DP_EVENTS > 0 ? DP_EVENTS : 1)

static const double DP_C[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
static const double DP_A[6][5] = {
    {0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}};
static const double DP_B[6] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784,
                               11.0 / 84};
static const double DP_E[7] = {-71.0 / 57600, 0, 71.0 / 16695, -71.0 / 1920,
                               17253.0 / 339200, -22.0 / 525, 1.0 / 40};
static const double DP_P[7][4] = {
    {1, -8048581381.0 / 2820520608, 8663915743.0 / 2820520608, -12715105075.0 / 11282082432},
    {0, 0, 0, 0},
    {0, 131558114200.0 / 32700410799, -68118460800.0 / 10900136933,
     87487479700.0 / 32700410799},
    {0, -1754552775.0 / 470086768, 14199869525.0 / 1410260304, -10690763975.0 / 1880347072},
    {0, 127303824393.0 / 49829197408, -318862633887.0 / 49829197408,
     701980252875.0 / 199316789632},
    {0, -282668133.0 / 205662961, 2019193451.0 / 616988883, -1453857185.0 / 822651844},
    {0, 40617522.0 / 29380423, -110615467.0 / 29380423, 69997945.0 / 29380423}};

static double dp_rms(const double *v)
{
    double s = 0.0;
    for (int i = 0; i < DP_N; ++i) s += v[i] * v[i];
    return sqrt(s / DP_N);
}

/* The state at time s within the step [t, t + h] from y with dense coefficients Q. */
static void dp_dense(double t, double h, const double *y, const double Q[][4], double s,
                     double *out)
{
    double x = (s - t) / h;
    for (int i = 0; i < DP_N; ++i) {
        double acc = 0.0, power = x;
        for (int k = 0; k < 4; ++k) { acc += Q[i][k] * power; power *= x; }
        out[i] = y[i] + h * acc;
    }
}

/* scipy's select_initial_step for an error estimator of order 4. */
static double dp_first_step(double t0, const double *y0, const double *f0, const double *p,
                            double t_end, double max_step, double rtol, const double *atol,
                            long *nfev)
{
    double scale[DP_N], v[DP_N], y1[DP_N], f1[DP_N];
    double interval = fabs(t_end - t0);
    if (interval == 0.0) return 0.0;
    for (int i = 0; i < DP_N; ++i) scale[i] = atol[i] + fabs(y0[i]) * rtol;
    for (int i = 0; i < DP_N; ++i) v[i] = y0[i] / scale[i];
    double d0 = dp_rms(v);
    for (int i = 0; i < DP_N; ++i) v[i] = f0[i] / scale[i];
    double d1 = dp_rms(v);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    if (h0 > interval) h0 = interval;
    for (int i = 0; i < DP_N; ++i) y1[i] = y0[i] + h0 * f0[i];
    dynsym_rhs(t0 + h0, y1, p, f1);
    ++*nfev;
    for (int i = 0; i < DP_N; ++i) v[i] = (f1[i] - f0[i]) / scale[i];
    double d2 = dp_rms(v) / h0;
    double big = d1 > d2 ? d1 : d2;
    double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / big, 0.2);
    double h = 100 * h0;
    if (h1 < h) h = h1;
    if (interval < h) h = interval;
    if (max_step < h) h = max_step;
    return h;
}

/* Time of the zero of event e in (t, t + h], by the Illinois variant of regula falsi. */
static double dp_event_root(int e, double t, double h, const double *y, const double Q[][4],
                            const double *p, double ga, double gb)
{
    double a = t, b = t + h, g[DP_EVENT_ARRAY], ys[DP_N];
    int side = 0;
    double tol = 4 * DBL_EPSILON * fmax(1.0, fabs(b));
    for (int it = 0; it < 200 && b - a > tol; ++it) {
        double s = (a * gb - b * ga) / (gb - ga);
        if (!(s > a && s < b)) s = 0.5 * (a + b);
        dp_dense(t, h, y, Q, s, ys);
        dynsym_events(s, ys, p, g);
        double gs = g[e];
        if ((gs > 0) == (gb > 0)) {
            b = s; gb = gs;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = s; ga = gs;
            if (side == 1) gb *= 0.5;
            side = 1;
        }
        if (gs == 0.0) return s;
    }
    return b;
}

static int dp_crossed(double before, double after, int direction)
{
    int up = before < 0 && after >= 0, down = before > 0 && after <= 0;
    return direction > 0 ? up : direction < 0 ? down : (up || down);
}

int dynsym_dopri5(double t0, double t_end, const double *y0, const double *p,
                  double rtol, const double *atol, double first_step, double max_step,
                  long max_steps, const double *t_out, int n_out, double *y_out,
                  const int *event_direction, const int *event_terminal, int max_events,
                  double *event_t, double *event_y, int *event_index, int *n_found,
                  long *stats, double *t_reached, double *y_end,
                  void (*progress)(double), int progress_reports)
{
    double y[DP_N], y_new[DP_N], stage[DP_N], K[7][DP_N], Q[DP_N][4];
    double err[DP_N], g_old[DP_EVENT_ARRAY], g_new[DP_EVENT_ARRAY];
    long nfev = 0, steps = 0, rejected_steps = 0;
    int out = 0, status = 0;
    int report_every = progress_reports > 0 ? n_out / progress_reports + 1 : n_out + 1;
    int next_report = report_every;
    double t = t0;
    *n_found = 0;
    memcpy(y, y0, sizeof y);
    while (out < n_out && t_out[out] <= t0) memcpy(y_out + DP_N * out++, y0, sizeof y);
    dynsym_rhs(t, y, p, K[0]);
    dynsym_events(t, y, p, g_old);
    nfev = 1;
    double h_abs = first_step > 0 ? first_step
        : dp_first_step(t, y, K[0], p, t_end, max_step, rtol, atol, &nfev);
    while (t < t_end && status == 0) {
        double min_step = 10 * fabs(nextafter(t, INFINITY) - t), h = 0.0, t_new = t;
        if (h_abs > max_step) h_abs = max_step;
        if (h_abs < min_step) h_abs = min_step;
        int rejected = 0, accepted = 0;
        while (!accepted) {
            if (h_abs < min_step) { status = -1; break; }
            t_new = t + h_abs;
            if (t_new > t_end) t_new = t_end;
            h = t_new - t;
            h_abs = h;
            for (int s = 1; s < 6; ++s) {
                for (int i = 0; i < DP_N; ++i) {
                    double acc = 0.0;
                    for (int j = 0; j < s; ++j) acc += DP_A[s][j] * K[j][i];
                    stage[i] = y[i] + h * acc;
                }
                dynsym_rhs(t + DP_C[s] * h, stage, p, K[s]);
            }
            for (int i = 0; i < DP_N; ++i) {
                double acc = 0.0;
                for (int j = 0; j < 6; ++j) acc += DP_B[j] * K[j][i];
                y_new[i] = y[i] + h * acc;
            }
            dynsym_rhs(t_new, y_new, p, K[6]);
            nfev += 6;
            int finite = 1;
            for (int i = 0; i < DP_N; ++i) {
                double acc = 0.0;
                for (int j = 0; j < 7; ++j) acc += DP_E[j] * K[j][i];
                double scale = atol[i] + fmax(fabs(y[i]), fabs(y_new[i])) * rtol;
                err[i] = h * acc / scale;
                finite &= isfinite(y_new[i]) && isfinite(K[6][i]);
            }
            if (!finite) { status = -3; break; }
            double norm = dp_rms(err);
            if (norm < 1) {
                double factor = norm == 0 ? DP_MAX_FACTOR
                    : fmin(DP_MAX_FACTOR, DP_SAFETY * pow(norm, -0.2));
                if (rejected) factor = fmin(1.0, factor);
                h_abs *= factor;
                accepted = 1;
            } else {
                h_abs *= fmax(DP_MIN_FACTOR, DP_SAFETY * pow(norm, -0.2));
                rejected = 1;
                ++rejected_steps;
            }
        }
        if (status != 0) break;
        ++steps;
        for (int i = 0; i < DP_N; ++i)
            for (int k = 0; k < 4; ++k) {
                double acc = 0.0;
                for (int j = 0; j < 7; ++j) acc += K[j][i] * DP_P[j][k];
                Q[i][k] = acc;
            }
        double t_stop = t_new;
        if (DP_EVENTS > 0) {
            dynsym_events(t_new, y_new, p, g_new);
            /* this step's events in time order (each event once); a terminal one ends
             * the run at its time */
            double roots[DP_EVENT_ARRAY];
            int pending[DP_EVENT_ARRAY];
            for (int e = 0; e < DP_EVENTS; ++e) {
                pending[e] = dp_crossed(g_old[e], g_new[e], event_direction[e]);
                if (pending[e])
                    roots[e] = dp_event_root(e, t, h, y, (const double (*)[4])Q, p,
                                             g_old[e], g_new[e]);
            }
            for (;;) {
                int next = -1;
                for (int e = 0; e < DP_EVENTS; ++e)
                    if (pending[e] && (next < 0 || roots[e] < roots[next])) next = e;
                if (next < 0 || roots[next] > t_stop) break;
                pending[next] = 0;
                if (*n_found < max_events) {
                    event_t[*n_found] = roots[next];
                    event_index[*n_found] = next;
                    dp_dense(t, h, y, (const double (*)[4])Q, roots[next],
                             event_y + DP_N * *n_found);
                    ++*n_found;
                }
                if (event_terminal[next]) { t_stop = roots[next]; status = 1; }
            }
        }
        while (out < n_out && t_out[out] <= t_stop) {
            dp_dense(t, h, y, (const double (*)[4])Q, t_out[out], y_out + DP_N * out);
            ++out;
        }
        if (progress && out >= next_report) {
            progress(t_stop);
            next_report = out + report_every;
        }
        if (status == 1) {
            dp_dense(t, h, y, (const double (*)[4])Q, t_stop, y);
            t = t_stop;
            break;
        }
        t = t_new;
        memcpy(y, y_new, sizeof y);
        memcpy(K[0], K[6], sizeof y);
        if (DP_EVENTS > 0) memcpy(g_old, g_new, sizeof g_old);
        if (steps >= max_steps && t < t_end) status = -2;
    }
    stats[0] = nfev;
    stats[1] = steps;
    stats[2] = rejected_steps;
    stats[3] = out;
    *t_reached = t;
    memcpy(y_end, y, sizeof y);
    return status;
}
