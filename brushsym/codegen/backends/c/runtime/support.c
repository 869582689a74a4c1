/* the points a kernel evaluates at a time, each pass of a block in the cache */
#define BRUSHSYM_BLOCK_ 256

static int brushsym_fail_(brushsym_error *err, int code, size_t index, const char *message)
{
    if (err) {
        err->code = code;
        err->index = index;
        err->message = message;
    }
    return code;
}
