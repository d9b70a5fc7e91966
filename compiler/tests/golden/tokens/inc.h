/* Included by macros.c. */
#pragma once
#define FROM_HEADER 42
