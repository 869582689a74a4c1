/* declarations shared by brushsym_friction.h and brushsym_transient.h */
#ifndef BRUSHSYM_FRICTION_COMMON_H
#define BRUSHSYM_FRICTION_COMMON_H

#ifndef BRUSHSYM_NUMERIC_H
/** Status codes returned by every function (0: success), as in brushsym_numeric.h. */
enum brushsym_status {
    BRUSHSYM_OK = 0, /**< success */
    BRUSHSYM_E_NONFINITE_INPUT = 1, /**< an argument is NaN or infinite */
    BRUSHSYM_E_CONDITION = 2, /**< an argument violates a condition of the model or of the paper */
    BRUSHSYM_E_CALLBACK = 3, /**< a callback returned a NaN or infinite value */
    BRUSHSYM_E_NONFINITE_OUTPUT = 4, /**< an output is NaN or infinite */
    BRUSHSYM_E_NULL = 5 /**< a NULL pointer was passed for an array or a callback */
};

/** Details of a failure, filled by every function when its err argument is not NULL. */
typedef struct brushsym_error {
    int code;            /**< a brushsym_status code */
    size_t index;        /**< index of the offending argument or node */
    const char *message; /**< static string naming the condition and its equation */
} brushsym_error;
#endif

/** Theories, patches and pressures of brushsym_friction_init. */
enum brushsym_friction_theory { BRUSHSYM_CLASSIC = 0, BRUSHSYM_EXACT = 1 };
enum brushsym_friction_patch { BRUSHSYM_RECTANGLE = 0, BRUSHSYM_ELLIPSE = 1 };
enum brushsym_friction_pressure {
    BRUSHSYM_PARABOLIC = 0,   /**< q* (1 - x^2/x_L(y)^2), Eq. (49) along each line y = const */
    BRUSHSYM_BIPARABOLIC = 1, /**< that times (1 - y^2/b^2) */
    BRUSHSYM_PARABOLOID = 2   /**< q* (1 - x^2/a^2 - y^2/b^2), ellipse only */
};

#endif /* BRUSHSYM_FRICTION_COMMON_H */
