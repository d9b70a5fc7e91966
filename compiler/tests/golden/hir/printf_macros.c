/* printf with formats made by the preprocessor: `__FILE__` joined with other literals,
   `__LINE__`, `#` stringification and `__VA_ARGS__`. */
#include "trax.h"

#define SHOW(x) printf(#x " = %f\n", (x))
#define WHERE(fmt, ...) printf(__FILE__ ":%d: " fmt, __LINE__, __VA_ARGS__)

void trax_main(void)
{
    float t = 0.5f;
    printf(__FILE__ ":%d\n", __LINE__);
    SHOW(t * 2.0f);
    WHERE("t = %f\n", t);
}
