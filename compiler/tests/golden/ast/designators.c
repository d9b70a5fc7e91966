/* Designations in initialisers. */
struct v3 { float x, y, z; };
struct ray { struct v3 org, dir; };
int a[4] = { [2] = 5, [0] = 1, 2 };
struct ray r = { .org.x = 1.0f, .dir = { .z = 2.0f }, .org.y = 3.0f };
