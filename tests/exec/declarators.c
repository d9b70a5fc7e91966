/* Parenthesised and abstract declarators: pointers to arrays (`float (*rows)[4]`), functions
 * returning them, arrays of pointers to arrays, casts and sizeof with abstract declarators,
 * typedefs of array and pointer-to-array types; address constants in global initialisers
 * (`&g`, `&t[2]`, `t + 1`, members, strings, functions) and file-scope compound literals. */
#include "trax.h"

struct material { float albedo; int kind; };

static float matrix[3][4] = { { 1, 2, 3, 4 }, { 5, 6, 7, 8 }, { 9, 10, 11, 12 } };
static float (*row_ptr)[4] = matrix + 1;
static float *cell = &matrix[2][3];
static int numbers[6] = { 10, 20, 30, 40, 50, 60 };
static int *mid = numbers + 3;
static const int *primes = (const int[]){ 2, 3, 5, 7, 11 };
static struct material gold = { 0.8f, 2 };
static const struct material *def = &(struct material){ 0.5f, 1 };
static float *albedo = &gold.albedo;
static const char *greeting = "hello" + 1;
static const char *const words[] = { "zero", "one", "two" };
typedef float vec4[4];
static vec4 *rows = matrix;
typedef int row3[3];

static float sum_row(float (*r)[4])
{
    float s = 0.0f;
    for (int i = 0; i < 4; i++)
        s += (*r)[i];
    return s;
}

static float trace(float m[][4], int n)
{
    float t = 0.0f;
    for (int i = 0; i < n; i++)
        t += m[i][i];
    return t;
}

static float (*nth_row(float (*m)[4], int i))[4] { return m + i; }

static void fill(int (*out)[3], int n)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 3; j++)
            out[i][j] = i * 3 + j;
}

void trax_main(void)
{
    int k = trax_getid(1); /* 0 on both builds */
    float (*r)[4] = matrix;
    printf("rows: %f %f %f\n", sum_row(r), sum_row(r + 2), sum_row(row_ptr));
    printf("index: %f %f %f\n", r[1][2], (*(r + 2))[k], (*row_ptr)[3]);
    printf("trace: %f\n", trace(matrix, 3));
    float (*third)[4] = nth_row(matrix, 2);
    printf("nth: %f %f\n", (*third)[0], nth_row(r, 1)[0][1]);
    row3 grid[2];
    fill(grid, 2);
    printf("grid: %d %d %d\n", grid[0][1], grid[1][0], grid[1][2]);
    int (*ap)[3] = &grid[1];
    int *flat = (int *)grid;
    int (*back)[3] = (int (*)[3])(flat + 3);
    printf("casts: %d %d %d\n", (*ap)[1], flat[4], back[0][2]);
    float *(cols[3]);
    for (int i = 0; i < 3; i++)
        cols[i] = &matrix[i][1];
    printf("array of pointers: %f %f\n", *cols[0], cols[2][1]);
    float (*table[2])[4] = { matrix, matrix + 2 };
    printf("array of row pointers: %f %f\n", table[1][0][3], (*table[0])[2]);
    printf("sizes: %u %u %u %u %d\n", (unsigned)sizeof(float[3][4]), (unsigned)sizeof(*r),
           (unsigned)sizeof(row3), (unsigned)sizeof(vec4[2]), sizeof(int (*)[3]) == sizeof(int *));
    printf("globals: %f %d %d %d\n", *cell, *mid, mid[-1], primes[4]);
    printf("materials: %f %d %f %d\n", def->albedo, def->kind, *albedo, gold.kind);
    *albedo = 0.25f;
    printf("through pointer: %f %s %s\n", gold.albedo, greeting, words[k + 2]);
    rows[1][1] = -6.0f;
    printf("typedef rows: %f %f\n", matrix[1][1], rows[2][0]);
    int *(*pp) = &mid;
    **pp += 5;
    printf("pointer to pointer: %d %d\n", numbers[3], (*pp)[1]);
}
