/* options.c - options by key, and the option table's public face. A bad
 * value leaves the option unchanged and the message names the option and
 * what is wrong with the value. */
#include <math.h>
#include "api/option_table.h"

#ifndef TFT_MINIMAL /* the minimal core's messages carry no numbers */
static void num(tfti_text *t, double v)
{
    t->at = tfti_text_g(t->buf, sizeof t->buf, t->at, v);
}

/* "[min, max]", "(min, max]" or "one of 4, 9" / "0 (none), 1 (huber)". */
static void allowed(tfti_text *t, const tfti_option_def *d)
{
    if (d->flags & TFT_OPTION_MIN_OR_MAX) {
        tfti_put(t, "one of ");
        num(t, d->min);
        tfti_put(t, ", ");
        num(t, d->max);
        return;
    }
    if (d->values) {
        tfti_put(t, "one of ");
        for (int v = (int)d->min; v <= (int)d->max; v++) {
            num(t, v);
            tfti_put(t, " (");
            tfti_put(t, d->values[v - (int)d->min]);
            tfti_put(t, v < (int)d->max ? "), " : ")");
        }
        return;
    }
    tfti_put(t, d->flags & TFT_OPTION_MIN_EXCLUDED ? "(" : "[");
    num(t, d->min);
    tfti_put(t, ", ");
    num(t, d->max);
    tfti_put(t, isinf(d->max) ? ")" : "]");
}
#endif

/* The failure naming d and what is wrong with value: a fraction, or (range)
 * out of range, then the range. */
static int refuse(tft_problem *p, const tfti_option_def *d, double value,
                  int range)
{
    tfti_text t = {{0}, 0};
    tfti_put(&t, "option ");
    tfti_put(&t, d->name);
#ifdef TFT_MINIMAL
    (void)value;
    tfti_put(&t, range ? ": value out of range" : ": not an integer");
#else
    tfti_put(&t, ": ");
    num(&t, value);
    tfti_put(&t, range ? " is out of range: it takes " : " is not an integer");
    if (range)
        allowed(&t, d);
#endif
    return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, t.buf);
}

static int in_range(const tfti_option_def *d, double v)
{
    if (d->flags & TFT_OPTION_MIN_OR_MAX)
        return v == d->min || v == d->max;
    if (d->flags & TFT_OPTION_MIN_EXCLUDED ? !(v > d->min) : !(v >= d->min))
        return 0;
    return v <= d->max;
}

/* 0 when the minimal core lacks the feature value asks for. */
static int full_value(const tfti_option_def *d, double value)
{
#ifdef TFT_MINIMAL
    return !(d->flags & TFTI_OPTION_FULL) || value == d->def;
#else
    (void)d, (void)value;
    return 1;
#endif
}

/* The public flags of d in this build. */
static int public_flags(const tfti_option_def *d)
{
    int f = d->flags & (TFT_OPTION_MIN_EXCLUDED | TFT_OPTION_MIN_OR_MAX);
#ifdef TFT_MINIMAL
    if (d->flags & TFTI_OPTION_FULL)
        f |= TFT_OPTION_DEFAULT_ONLY;
#endif
    return f;
}

int tft_set_option(tft_problem *p, int key, double value)
{
    int rc = tfti_check(p);
    const tfti_option_def *d = tfti_option_find(key);
    if (rc)
        return rc;
    if (!d) {
        tfti_text t = {{0}, 0};
        tfti_put(&t, "unknown option key");
#ifndef TFT_MINIMAL
        tfti_put(&t, " ");
        num(&t, key);
#endif
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, t.buf);
    }
    if (!isfinite(value)) {
        tfti_text t = {{0}, 0};
        tfti_put(&t, "option ");
        tfti_put(&t, d->name);
        return tfti_api_fail(p, TFT_ERR_NONFINITE, t.buf);
    }
    if (d->type != TFT_OPTION_REAL && value != floor(value))
        return refuse(p, d, value, 0);
    if (!in_range(d, value))
        return refuse(p, d, value, 1);
    if (!full_value(d, value)) {
        tfti_text t = {{0}, 0};
        tfti_put(&t, "option ");
        tfti_put(&t, d->name);
        tfti_put(&t, ": the minimal core takes its default only");
        return tfti_api_fail(p, TFT_ERR_UNSUPPORTED, t.buf);
    }
    unsigned char *at = (unsigned char *)p + d->offset;
    if (d->type == TFT_OPTION_REAL)
        *(double *)(void *)at = value;
    else
        *(int *)(void *)at = (int)value;
    return TFT_OK;
}

int tft_get_option(const tft_problem *p, int key, double *value)
{
    int rc = tfti_check(p);
    const tfti_option_def *d = tfti_option_find(key);
    if (rc)
        return rc;
    if (!value || !d)
        return TFT_ERR_INVALID_ARGUMENT;
    const unsigned char *at = (const unsigned char *)p + d->offset;
    *value = d->type == TFT_OPTION_REAL ? *(const double *)(const void *)at
                                        : *(const int *)(const void *)at;
    return TFT_OK;
}

int tft_option_count(void) { return tfti_option_count(); }

int tft_option_info(int key, const char **name, int *type, int *flags,
                    double *min, double *max, double *default_value)
{
    const tfti_option_def *d = tfti_option_find(key);
    if (!d)
        return TFT_ERR_INVALID_ARGUMENT;
    if (name)
        *name = d->name;
    if (type)
        *type = d->type;
    if (flags)
        *flags = public_flags(d);
    if (min)
        *min = d->min;
    if (max)
        *max = d->max;
    if (default_value)
        *default_value = d->def;
    return TFT_OK;
}

const char *tft_option_help(int key)
{
    const tfti_option_def *d = tfti_option_find(key);
    return d ? d->help : NULL;
}

/* Equal names, '-' and '_' alike. */
static int same_name(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a == '-' ? '_' : *a, y = *b == '-' ? '_' : *b;
        if (x != y)
            return 0;
    }
    return *a == *b;
}

int tft_option_key(const char *name, int *key)
{
    if (!name || !key)
        return TFT_ERR_INVALID_ARGUMENT;
    for (int k = 1; k <= tfti_option_count(); k++)
        if (same_name(name, tfti_option_find(k)->name)) {
            *key = k;
            return TFT_OK;
        }
    return TFT_ERR_INVALID_ARGUMENT;
}

const char *tft_option_value_name(int key, int value)
{
    const tfti_option_def *d = tfti_option_find(key);
    if (!d || !d->values || value < (int)d->min || value > (int)d->max)
        return NULL;
    return d->values[value - (int)d->min];
}

int tft_option_value(int key, const char *name, double *value)
{
    const tfti_option_def *d = tfti_option_find(key);
    if (!d || !d->values || !name || !value)
        return TFT_ERR_INVALID_ARGUMENT;
    for (int v = (int)d->min; v <= (int)d->max; v++)
        if (same_name(name, d->values[v - (int)d->min])) {
            *value = v;
            return TFT_OK;
        }
    return TFT_ERR_INVALID_ARGUMENT;
}
