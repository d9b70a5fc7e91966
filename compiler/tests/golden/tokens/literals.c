/* Numeric and character constants after phase 7. Floating constants are float. */
int i[] = { 0, 7, 017, 0x1F, 2147483647, 0xFFFFFFFF, 42u, 42U };
float f[] = { 1.5, 1.5f, .25, 1., 1e3, 2.5E-1F, 3.4028234e38 };
int c[] = { 'a', '\n', '\0', '\x41', '\101', '\'' };
