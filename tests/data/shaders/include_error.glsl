// Included by include_error.frag (tests/test_check_shaders.cpp): an undeclared identifier on
// line 5.

vec3 brighten(vec3 c) {
    return c * undeclared_gain;
}
