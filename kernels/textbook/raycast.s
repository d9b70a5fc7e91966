	REG	$HI
	REG	$LO
	REG	$zero
	REG	$at
	REG	$1
	REG	$2
	REG	$3
	REG	$4
	REG	$5
	REG	$6
	REG	$7
	REG	$8
	REG	$9
	REG	$10
	REG	$11
	REG	$12
	REG	$13
	REG	$14
	REG	$15
	REG	$16
	REG	$17
	REG	$18
	REG	$19
	REG	$20
	REG	$21
	REG	$22
	REG	$23
	REG	$24
	REG	$25
	REG	$26
	REG	$27
	REG	$gp
	REG	$sp
	REG	$fp
	REG	$ra
	REG	$f0
	REG	$f1
	REG	$f2
	REG	$f3
	REG	$f4
	REG	$f5
	REG	$f6
	REG	$f7
	REG	$f8
	REG	$f9
	REG	$f10
	REG	$f11
	REG	$f12
	REG	$f13
	REG	$f14
	REG	$f15
	REG	$f16
	REG	$f17
	REG	$f18
	REG	$f19
	REG	$f20
	REG	$f21
	REG	$f22
	REG	$f23
	REG	$f24
	REG	$f25
	REG	$f26
	REG	$f27
	REG	$f28
	REG	$f29
	REG	$f30
	REG	$f31
	REG	$fcc0
.TRaX_START_PREAMBLE:
	xor_m	$zero, $zero, $zero
	xor_m	$gp, $gp, $gp
	LOADIMM	$sp, 8192
	bal	$ra, .TRaX_INIT
	nop
.start:
	bal	$ra, main
	nop
	HALT
	.file	1 "kernels/textbook/raycast.c"
	#@inline	1 trace 1 254 9 0
	#@inline	2 scene_init 1 249 5 0
	#@inline	3 vec_load 1 99 5 2
	#@inline	4 vec_load 1 100 5 2
	#@inline	5 vec_load 1 101 5 2
	#@inline	6 vec_load 1 102 5 2
	#@inline	7 vec_load 1 103 5 2
	#@inline	8 vec_load 1 104 5 2
	#@inline	9 write_color 1 256 9 0
	#@inline	10 clamp01 1 238 12 9
	#@inline	11 shade 1 255 9 0
	#@inline	12 occluded 1 223 14 11
	#@inline	13 intersect_triangle 1 177 13 12
	#@inline	14 camera_ray 1 253 9 0
	#@inline	15 vec_normalize 1 116 5 14
	#@inline	16 vec_dot 1 75 23 15
	#@inline	17 vec_scale 1 76 5 15
	#@inline	18 intersect_triangle 1 160 13 1
	#@inline	19 vec_load 1 125 5 18
	#@inline	20 vec_load 1 127 5 18
	#@inline	21 vec_load 1 126 5 18
	#@inline	22 vec_sub 1 129 5 18
	#@inline	23 vec_cross 1 130 5 18
	#@inline	24 vec_sub 1 128 5 18
	#@inline	25 vec_dot 1 131 11 18
	#@inline	26 vec_sub 1 135 5 18
	#@inline	27 vec_dot 1 136 9 18
	#@inline	28 vec_cross 1 139 5 18
	#@inline	29 vec_dot 1 140 9 18
	#@inline	30 vec_dot 1 143 9 18
	#@inline	31 triangle_normal 1 206 5 11
	#@inline	32 vec_load 1 186 5 31
	#@inline	33 vec_load 1 187 5 31
	#@inline	34 vec_load 1 188 5 31
	#@inline	35 vec_sub 1 189 5 31
	#@inline	36 vec_sub 1 190 5 31
	#@inline	37 vec_cross 1 191 5 31
	#@inline	38 vec_normalize 1 192 5 31
	#@inline	39 vec_dot 1 75 23 38
	#@inline	40 vec_scale 1 76 5 38
	#@inline	41 vec_dot 1 207 9 11
	#@inline	42 vec_sub 1 212 5 11
	#@inline	43 vec_dot 1 213 18 11
	#@inline	44 vec_scale 1 214 5 11
	#@inline	45 vec_dot 1 217 11 11
	#@inline	46 vec_load 1 125 5 13
	#@inline	47 vec_load 1 127 5 13
	#@inline	48 vec_load 1 126 5 13
	#@inline	49 vec_sub 1 129 5 13
	#@inline	50 vec_cross 1 130 5 13
	#@inline	51 vec_sub 1 128 5 13
	#@inline	52 vec_dot 1 131 11 13
	#@inline	53 vec_sub 1 135 5 13
	#@inline	54 vec_dot 1 136 9 13
	#@inline	55 vec_cross 1 139 5 13
	#@inline	56 vec_dot 1 140 9 13
	#@inline	57 vec_dot 1 143 9 13
	#@inline	58 vec_load 1 227 5 11
	#@inline	59 clamp01 1 236 12 9
	#@inline	60 clamp01 1 237 12 9
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -40
	LOAD	$24, $zero, 10
	LOAD	$1, $zero, 12
	LOAD	$27, $zero, 11
	.loc	1 156 14	#@in 1
	LOADIMM	$19, 1
	.loc	1 42 12	#@in 3
	LOAD	$f12, $24, 0
	.loc	1 43 12	#@in 3
	LOAD	$f9, $24, 1
	.loc	1 44 12	#@in 3
	LOAD	$f4, $24, 2
	.loc	1 42 12	#@in 4
	LOAD	$9, $24, 12
	sw	$9, 28($sp)
	.loc	1 43 12	#@in 4
	LOAD	$10, $24, 13
	sw	$10, 32($sp)
	.loc	1 44 12	#@in 4
	LOAD	$11, $24, 14
	sw	$11, 24($sp)
	.loc	1 42 12	#@in 5
	LOAD	$11, $24, 15
	.loc	1 43 12	#@in 5
	LOAD	$12, $24, 16
	.loc	1 44 12	#@in 5
	LOAD	$13, $24, 17
	.loc	1 42 12	#@in 6
	LOAD	$14, $24, 18
	.loc	1 43 12	#@in 6
	LOAD	$15, $24, 19
	.loc	1 44 12	#@in 6
	LOAD	$24, $24, 20
	.loc	1 42 12	#@in 7
	LOAD	$25, $1, 0
	.loc	1 43 12	#@in 7
	LOAD	$26, $1, 1
	.loc	1 44 12	#@in 7
	LOAD	$f15, $1, 2
	.loc	1 42 12	#@in 8
	LOAD	$f11, $27, 0
	sw	$f11, 4($sp)
	.loc	1 43 12	#@in 8
	LOAD	$f13, $27, 1
	sw	$f13, 8($sp)
	.loc	1 44 12	#@in 8
	LOAD	$f19, $27, 2
	sw	$f19, 12($sp)
	.loc	1 250 16
	ATOMIC_INC	$f8, $zero
	LOAD	$f3, $zero, 1
	LOAD	$f10, $zero, 4
	LOAD	$f5, $zero, 29
	LOAD	$f6, $zero, 28
	LOAD	$f7, $zero, 2
	LOAD	$1, $zero, 5
	LOAD	$27, $zero, 9
	LOAD	$2, $zero, 7
	.loc	1 250 36
	mul	$3, $f3, $f10
	LOADIMM	$4, 1065353216
	.loc	1 81 13	#@in 10
	LOADIMM	$f10, 0
	sw	$f10, 0($sp)
	LOADIMM	$6, 3
	LOADIMM	$7, 25
	LOADIMM	$f0, 1045220557
	LOADIMM	$f1, 1061997773
	.loc	1 11 15	#@in 13
	LOADIMM	$f14, 953267991
	.loc	1 132 15	#@in 13
	LOADIMM	$f2, 841731191
	LOADIMM	$f16, 2147483647
	.loc	1 12 23	#@in 11
	LOADIMM	$f17, 1008981770
	LOADIMM	$f18, -1082130432
	.loc	1 158 21	#@in 1
	LOADIMM	$8, 1900671690
	sw	$8, 16($sp)
	LOADIMM	$16, 11
	.loc	1 111 16	#@in 14
	LOADIMM	$17, 1073741824
	.loc	1 250 36
	slt	$8, $f8, $3
	.loc	1 111 17	#@in 14
	LOADIMM	$18, 1056964608
	.loc	1 156 14	#@in 1
	negu	$9, $19
	.loc	1 250 36
	beqz	$8, .trax_main.66
	sw	$9, 20($sp)
.trax_main.3:
	.loc	1 251 17
	div	$zero, $f8, $f3
	mul	$5, $f5, $16
	addu	$5, $f6, $5
	addiu	$20, $5, -11
	mfhi	$8
	.loc	1 110 17	#@in 14
	cvt_s_w	$8, $8
	.loc	1 252 17
	mflo	$9
	.loc	1 110 17	#@in 14
	add_s	$8, $8, $18
	.loc	1 111 17	#@in 14
	cvt_s_w	$9, $9
	mul_s	$8, $8, $17
	add_s	$9, $9, $18
	mul_s	$8, $8, $f7
	.loc	1 111 16	#@in 14
	mul_s	$9, $9, $17
	sub_s	$f19, $8, $4
	mul_s	$8, $9, $1
	.loc	1 114 28	#@in 14
	mul_s	$9, $f19, $12
	.loc	1 111 16	#@in 14
	sub_s	$8, $8, $4
	.loc	1 113 28	#@in 14
	mul_s	$f10, $f19, $11
	lw	$10, 32($sp)
	.loc	1 114 16	#@in 14
	add_s	$9, $10, $9
	.loc	1 114 46	#@in 14
	mul_s	$5, $8, $15
	lw	$f11, 28($sp)
	.loc	1 113 16	#@in 14
	add_s	$f10, $f11, $f10
	.loc	1 113 46	#@in 14
	mul_s	$f11, $8, $14
	.loc	1 115 28	#@in 14
	mul_s	$19, $f19, $13
	.loc	1 114 16	#@in 14
	add_s	$f19, $9, $5
	.loc	1 113 16	#@in 14
	add_s	$f13, $f10, $f11
	lw	$10, 24($sp)
	.loc	1 115 16	#@in 14
	add_s	$9, $10, $19
	.loc	1 115 46	#@in 14
	mul_s	$8, $8, $24
	.loc	1 63 12	#@in 16
	mul_s	$5, $f13, $f13
	.loc	1 63 26	#@in 16
	mul_s	$10, $f19, $f19
	.loc	1 115 16	#@in 14
	add_s	$8, $9, $8
	.loc	1 63 12	#@in 16
	add_s	$9, $5, $10
	.loc	1 63 40	#@in 16
	mul_s	$10, $8, $8
	.loc	1 63 12	#@in 16
	add_s	$9, $9, $10
	FPINVSQRT	$9, $9
	.loc	1 69 5	#@in 17
	mul_s	$f20, $f19, $9
	.loc	1 70 5	#@in 17
	mul_s	$22, $8, $9
	.loc	1 158 21	#@in 1
	blez	$f5, .trax_main.5
	.loc	1 68 5	#@in 17
	mul_s	$f26, $f13, $9
.trax_main.4:
	lw	$21, 20($sp)
	lw	$23, 16($sp)
	.loc	1 158 21	#@in 1
	j	.trax_main.6
	move	$fp, $f6
.trax_main.5:
	lw	$21, 20($sp)
	j	.trax_main.24
	lw	$23, 16($sp)
.trax_main.6:
	.loc	1 42 12	#@in 19
	LOAD	$f27, $fp, 0
	.loc	1 43 12	#@in 19
	LOAD	$f28, $fp, 1
	.loc	1 44 12	#@in 19
	LOAD	$f24, $fp, 2
	.loc	1 42 12	#@in 20
	LOAD	$8, $fp, 6
	.loc	1 43 12	#@in 20
	LOAD	$f11, $fp, 7
	.loc	1 44 12	#@in 20
	LOAD	$f10, $fp, 8
	.loc	1 42 12	#@in 21
	LOAD	$5, $fp, 3
	.loc	1 43 12	#@in 21
	LOAD	$9, $fp, 4
	.loc	1 50 14	#@in 22
	sub_s	$f21, $f11, $f28
	.loc	1 51 14	#@in 22
	sub_s	$f30, $f10, $f24
	.loc	1 49 14	#@in 22
	sub_s	$f22, $8, $f27
	.loc	1 44 12	#@in 21
	LOAD	$8, $fp, 5
	.loc	1 56 14	#@in 23
	mul_s	$f10, $f20, $f30
	.loc	1 56 28	#@in 23
	mul_s	$f11, $22, $f21
	.loc	1 57 14	#@in 23
	mul_s	$f13, $22, $f22
	.loc	1 57 28	#@in 23
	mul_s	$f19, $f26, $f30
	.loc	1 49 14	#@in 24
	sub_s	$f25, $5, $f27
	.loc	1 56 14	#@in 23
	sub_s	$f11, $f10, $f11
	.loc	1 50 14	#@in 24
	sub_s	$f10, $9, $f28
	.loc	1 57 14	#@in 23
	sub_s	$f19, $f13, $f19
	.loc	1 58 14	#@in 23
	mul_s	$9, $f26, $f21
	.loc	1 58 28	#@in 23
	mul_s	$f23, $f20, $f22
	.loc	1 63 12	#@in 25
	mul_s	$f13, $f25, $f11
	.loc	1 63 26	#@in 25
	mul_s	$f29, $f10, $f19
	.loc	1 51 14	#@in 24
	sub_s	$5, $8, $f24
	.loc	1 58 14	#@in 23
	sub_s	$8, $9, $f23
	.loc	1 63 12	#@in 25
	add_s	$9, $f13, $f29
	.loc	1 63 40	#@in 25
	mul_s	$10, $5, $8
	.loc	1 63 12	#@in 25
	add_s	$9, $9, $10
	and_m	$10, $9, $f16
	.loc	1 132 15	#@in 18
	c_olt_s	$10, $f2
	bc1t	.trax_main.21
	.loc	1 49 14	#@in 26
	sub_s	$f13, $f12, $f27
.trax_main.8:
	FPINV	$f23, $9
	.loc	1 50 14	#@in 26
	sub_s	$f27, $f9, $f28
	.loc	1 63 12	#@in 27
	mul_s	$f11, $f13, $f11
	.loc	1 63 26	#@in 27
	mul_s	$10, $f27, $f19
	.loc	1 51 14	#@in 26
	sub_s	$9, $f4, $f24
	.loc	1 63 12	#@in 27
	add_s	$10, $f11, $10
	.loc	1 63 40	#@in 27
	mul_s	$8, $9, $8
	.loc	1 63 12	#@in 27
	add_s	$8, $10, $8
	.loc	1 136 9	#@in 18
	mul_s	$f11, $8, $f23
	.loc	1 137 13	#@in 18
	c_olt_s	$f11, $zero
	bc1t	.trax_main.21
	.loc	1 137 25	#@in 18
	c_olt_s	$4, $f11
.trax_main.10:
	bc1t	.trax_main.21
	nop
.trax_main.12:
	.loc	1 56 14	#@in 28
	mul_s	$8, $f27, $5
	.loc	1 56 28	#@in 28
	mul_s	$f19, $9, $f10
	.loc	1 57 14	#@in 28
	mul_s	$9, $9, $f25
	.loc	1 57 28	#@in 28
	mul_s	$10, $f13, $5
	.loc	1 56 14	#@in 28
	sub_s	$8, $8, $f19
	.loc	1 57 14	#@in 28
	sub_s	$5, $9, $10
	.loc	1 58 14	#@in 28
	mul_s	$9, $f13, $f10
	.loc	1 58 28	#@in 28
	mul_s	$f13, $f27, $f25
	.loc	1 63 12	#@in 29
	mul_s	$f10, $f26, $8
	.loc	1 63 26	#@in 29
	mul_s	$10, $f20, $5
	.loc	1 58 14	#@in 28
	sub_s	$9, $9, $f13
	.loc	1 63 12	#@in 29
	add_s	$10, $f10, $10
	.loc	1 63 40	#@in 29
	mul_s	$f10, $22, $9
	.loc	1 63 12	#@in 29
	add_s	$10, $10, $f10
	.loc	1 140 9	#@in 18
	mul_s	$10, $10, $f23
	.loc	1 141 13	#@in 18
	c_olt_s	$10, $zero
	bc1t	.trax_main.21
	.loc	1 141 21	#@in 18
	add_s	$10, $f11, $10
.trax_main.14:
	.loc	1 141 29	#@in 18
	c_olt_s	$4, $10
	bc1t	.trax_main.21
	nop
.trax_main.16:
	.loc	1 63 12	#@in 30
	mul_s	$8, $f22, $8
	.loc	1 63 26	#@in 30
	mul_s	$10, $f21, $5
	.loc	1 63 40	#@in 30
	mul_s	$9, $f30, $9
	.loc	1 63 12	#@in 30
	add_s	$8, $8, $10
	add_s	$8, $8, $9
	.loc	1 143 9	#@in 18
	mul_s	$8, $8, $f23
	.loc	1 11 15	#@in 18
	c_ole_s	$8, $f14
	bc1t	.trax_main.21
	.loc	1 144 28	#@in 18
	c_ole_s	$23, $8
.trax_main.18:
	bc1t	.trax_main.21
	c_olt_s	$8, $23
.trax_main.20:
	FPMIN	$23, $8, $23
	movt	$21, $fp, $fcc0
.trax_main.21:
	.loc	1 158 21	#@in 1
	bne	$fp, $20, .trax_main.6
	addiu	$fp, $fp, 11
.trax_main.24:
	.loc	1 202 18	#@in 11
	bgez	$21, .trax_main.26
	lw	$8, 12($sp)
.trax_main.25:
	lw	$9, 4($sp)
	j	.trax_main.54
	lw	$5, 8($sp)
.trax_main.26:
	.loc	1 42 12	#@in 32
	LOAD	$8, $21, 0
	.loc	1 43 12	#@in 32
	LOAD	$f11, $21, 1
	.loc	1 44 12	#@in 32
	LOAD	$f10, $21, 2
	.loc	1 42 12	#@in 33
	LOAD	$9, $21, 3
	.loc	1 43 12	#@in 33
	LOAD	$5, $21, 4
	.loc	1 44 12	#@in 33
	LOAD	$f19, $21, 5
	.loc	1 42 12	#@in 34
	LOAD	$f13, $21, 6
	.loc	1 43 12	#@in 34
	LOAD	$fp, $21, 7
	.loc	1 44 12	#@in 34
	LOAD	$19, $21, 8
	.loc	1 50 14	#@in 35
	sub_s	$5, $5, $f11
	.loc	1 51 14	#@in 35
	sub_s	$f19, $f19, $f10
	.loc	1 50 14	#@in 36
	sub_s	$f11, $fp, $f11
	.loc	1 51 14	#@in 36
	sub_s	$19, $19, $f10
	.loc	1 49 14	#@in 36
	sub_s	$f10, $f13, $8
	.loc	1 49 14	#@in 35
	sub_s	$f13, $9, $8
	.loc	1 56 14	#@in 37
	mul_s	$8, $5, $19
	.loc	1 56 28	#@in 37
	mul_s	$9, $f19, $f11
	.loc	1 57 14	#@in 37
	mul_s	$f19, $f19, $f10
	.loc	1 57 28	#@in 37
	mul_s	$10, $f13, $19
	.loc	1 56 14	#@in 37
	sub_s	$8, $8, $9
	.loc	1 57 14	#@in 37
	sub_s	$9, $f19, $10
	.loc	1 58 14	#@in 37
	mul_s	$f11, $f13, $f11
	.loc	1 58 28	#@in 37
	mul_s	$5, $5, $f10
	.loc	1 63 12	#@in 39
	mul_s	$f10, $8, $8
	.loc	1 63 26	#@in 39
	mul_s	$f13, $9, $9
	.loc	1 58 14	#@in 37
	sub_s	$5, $f11, $5
	.loc	1 63 12	#@in 39
	add_s	$10, $f10, $f13
	.loc	1 63 40	#@in 39
	mul_s	$f10, $5, $5
	.loc	1 63 12	#@in 39
	add_s	$10, $10, $f10
	FPINVSQRT	$f10, $10
	.loc	1 68 5	#@in 40
	mul_s	$f23, $8, $f10
	.loc	1 69 5	#@in 40
	mul_s	$f22, $9, $f10
	.loc	1 63 12	#@in 41
	mul_s	$8, $f23, $f26
	.loc	1 63 26	#@in 41
	mul_s	$10, $f22, $f20
	.loc	1 70 5	#@in 40
	mul_s	$f24, $5, $f10
	.loc	1 63 12	#@in 41
	add_s	$8, $8, $10
	.loc	1 63 40	#@in 41
	mul_s	$9, $f24, $22
	.loc	1 63 12	#@in 41
	add_s	$8, $8, $9
	.loc	1 207 32	#@in 11
	c_olt_s	$zero, $8
	bc1f	.trax_main.29
	nop
.trax_main.28:
	mul_s	$f23, $f23, $f18
	mul_s	$f22, $f22, $f18
	mul_s	$f24, $f24, $f18
.trax_main.29:
	.loc	1 209 22	#@in 11
	mul_s	$8, $23, $f26
	.loc	1 210 22	#@in 11
	mul_s	$9, $23, $f20
	.loc	1 209 11	#@in 11
	add_s	$5, $f12, $8
	.loc	1 210 11	#@in 11
	add_s	$f10, $f9, $9
	.loc	1 211 22	#@in 11
	mul_s	$f11, $23, $22
	.loc	1 49 14	#@in 42
	sub_s	$8, $25, $5
	.loc	1 50 14	#@in 42
	sub_s	$9, $26, $f10
	.loc	1 211 11	#@in 11
	add_s	$f11, $f4, $f11
	.loc	1 63 12	#@in 43
	mul_s	$f19, $8, $8
	.loc	1 63 26	#@in 43
	mul_s	$10, $9, $9
	.loc	1 51 14	#@in 42
	sub_s	$f13, $f15, $f11
	.loc	1 63 12	#@in 43
	add_s	$10, $f19, $10
	.loc	1 63 40	#@in 43
	mul_s	$f19, $f13, $f13
	.loc	1 63 12	#@in 43
	add_s	$10, $10, $f19
	FPINVSQRT	$f19, $10
	.loc	1 213 12	#@in 11
	FPSQRT	$22, $10
	.loc	1 68 5	#@in 44
	mul_s	$23, $8, $f19
	.loc	1 69 5	#@in 44
	mul_s	$fp, $9, $f19
	.loc	1 63 12	#@in 45
	mul_s	$8, $f23, $23
	.loc	1 63 26	#@in 45
	mul_s	$9, $f22, $fp
	.loc	1 70 5	#@in 44
	mul_s	$f20, $f13, $f19
	.loc	1 63 12	#@in 45
	add_s	$8, $8, $9
	.loc	1 63 40	#@in 45
	mul_s	$9, $f24, $f20
	.loc	1 63 12	#@in 45
	add_s	$f21, $8, $9
	.loc	1 218 15	#@in 11
	c_olt_s	$zero, $f21
	bc1f	.trax_main.53
	move	$f19, $f0
.trax_main.31:
	.loc	1 12 23	#@in 11
	mul_s	$8, $f17, $f23
	mul_s	$9, $f17, $f22
	mul_s	$f13, $f17, $f24
	.loc	1 219 24	#@in 11
	add_s	$f22, $5, $8
	.loc	1 220 24	#@in 11
	add_s	$f23, $f10, $9
	.loc	1 175 21	#@in 12
	blez	$f5, .trax_main.52
	.loc	1 221 24	#@in 11
	add_s	$f24, $f11, $f13
.trax_main.32:
	move	$f25, $f6
.trax_main.34:
	.loc	1 42 12	#@in 46
	LOAD	$5, $f25, 0
	.loc	1 43 12	#@in 46
	LOAD	$f10, $f25, 1
	.loc	1 44 12	#@in 46
	LOAD	$f30, $f25, 2
	.loc	1 42 12	#@in 47
	LOAD	$8, $f25, 6
	.loc	1 43 12	#@in 47
	LOAD	$9, $f25, 7
	.loc	1 44 12	#@in 47
	LOAD	$f13, $f25, 8
	.loc	1 42 12	#@in 48
	LOAD	$f19, $f25, 3
	.loc	1 43 12	#@in 48
	LOAD	$f11, $f25, 4
	.loc	1 50 14	#@in 49
	sub_s	$f26, $9, $f10
	.loc	1 51 14	#@in 49
	sub_s	$f27, $f13, $f30
	.loc	1 49 14	#@in 49
	sub_s	$f28, $8, $5
	.loc	1 44 12	#@in 48
	LOAD	$f13, $f25, 5
	.loc	1 56 14	#@in 50
	mul_s	$8, $fp, $f27
	.loc	1 56 28	#@in 50
	mul_s	$19, $f20, $f26
	.loc	1 57 14	#@in 50
	mul_s	$9, $f20, $f28
	.loc	1 57 28	#@in 50
	mul_s	$f29, $23, $f27
	.loc	1 49 14	#@in 51
	sub_s	$f31, $f19, $5
	.loc	1 56 14	#@in 50
	sub_s	$f19, $8, $19
	.loc	1 50 14	#@in 51
	sub_s	$f11, $f11, $f10
	.loc	1 57 14	#@in 50
	sub_s	$8, $9, $f29
	.loc	1 58 14	#@in 50
	mul_s	$9, $23, $f26
	.loc	1 58 28	#@in 50
	mul_s	$f29, $fp, $f28
	.loc	1 63 12	#@in 52
	mul_s	$19, $f31, $f19
	.loc	1 63 26	#@in 52
	mul_s	$10, $f11, $8
	.loc	1 51 14	#@in 51
	sub_s	$f13, $f13, $f30
	.loc	1 58 14	#@in 50
	sub_s	$9, $9, $f29
	.loc	1 63 12	#@in 52
	add_s	$10, $19, $10
	.loc	1 63 40	#@in 52
	mul_s	$19, $f13, $9
	.loc	1 63 12	#@in 52
	add_s	$10, $10, $19
	and_m	$19, $10, $f16
	.loc	1 132 15	#@in 13
	c_olt_s	$19, $f2
	bc1t	.trax_main.49
	.loc	1 49 14	#@in 53
	sub_s	$19, $f22, $5
.trax_main.36:
	FPINV	$f29, $10
	.loc	1 50 14	#@in 53
	sub_s	$f10, $f23, $f10
	.loc	1 63 12	#@in 54
	mul_s	$5, $19, $f19
	.loc	1 63 26	#@in 54
	mul_s	$f19, $f10, $8
	.loc	1 51 14	#@in 53
	sub_s	$8, $f24, $f30
	.loc	1 63 12	#@in 54
	add_s	$5, $5, $f19
	.loc	1 63 40	#@in 54
	mul_s	$f19, $8, $9
	.loc	1 63 12	#@in 54
	add_s	$5, $5, $f19
	.loc	1 136 9	#@in 13
	mul_s	$5, $5, $f29
	.loc	1 137 13	#@in 13
	c_olt_s	$5, $zero
	bc1t	.trax_main.49
	.loc	1 137 25	#@in 13
	c_olt_s	$4, $5
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 56 14	#@in 55
	mul_s	$f19, $f10, $f13
	.loc	1 56 28	#@in 55
	mul_s	$9, $8, $f11
	.loc	1 57 14	#@in 55
	mul_s	$10, $8, $f31
	.loc	1 57 28	#@in 55
	mul_s	$f13, $19, $f13
	.loc	1 56 14	#@in 55
	sub_s	$8, $f19, $9
	.loc	1 57 14	#@in 55
	sub_s	$f13, $10, $f13
	.loc	1 58 14	#@in 55
	mul_s	$f11, $19, $f11
	.loc	1 58 28	#@in 55
	mul_s	$f19, $f10, $f31
	.loc	1 63 12	#@in 56
	mul_s	$f10, $23, $8
	.loc	1 63 26	#@in 56
	mul_s	$10, $fp, $f13
	.loc	1 58 14	#@in 55
	sub_s	$9, $f11, $f19
	.loc	1 63 12	#@in 56
	add_s	$f10, $f10, $10
	.loc	1 63 40	#@in 56
	mul_s	$f11, $f20, $9
	.loc	1 63 12	#@in 56
	add_s	$f10, $f10, $f11
	.loc	1 140 9	#@in 13
	mul_s	$f10, $f10, $f29
	.loc	1 141 13	#@in 13
	c_olt_s	$f10, $zero
	bc1t	.trax_main.49
	.loc	1 141 21	#@in 13
	add_s	$5, $5, $f10
.trax_main.42:
	.loc	1 141 29	#@in 13
	c_olt_s	$4, $5
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 63 12	#@in 57
	mul_s	$5, $f28, $8
	.loc	1 63 26	#@in 57
	mul_s	$f10, $f26, $f13
	.loc	1 63 40	#@in 57
	mul_s	$f11, $f27, $9
	.loc	1 63 12	#@in 57
	add_s	$5, $5, $f10
	add_s	$10, $5, $f11
	.loc	1 143 9	#@in 13
	mul_s	$8, $10, $f29
	.loc	1 11 15	#@in 13
	c_ole_s	$8, $f14
	bc1t	.trax_main.49
	.loc	1 144 28	#@in 13
	c_ole_s	$22, $8
.trax_main.46:
	bc1f	.trax_main.53
	move	$f19, $f0
.trax_main.49:
	.loc	1 175 21	#@in 12
	bne	$f25, $20, .trax_main.34
	addiu	$f25, $f25, 11
.trax_main.52:
	mul_s	$5, $f1, $f21
	add_s	$f19, $f0, $5
.trax_main.53:
	.loc	1 226 11	#@in 11
	LOAD	$5, $21, 10
	mul	$5, $5, $7
	.loc	1 227 19	#@in 11
	addu	$5, $27, $5
	.loc	1 42 12	#@in 58
	LOAD	$f10, $5, 4
	.loc	1 43 12	#@in 58
	LOAD	$f11, $5, 5
	.loc	1 44 12	#@in 58
	LOAD	$f13, $5, 6
	.loc	1 228 16	#@in 11
	mul_s	$9, $f10, $f19
	.loc	1 229 16	#@in 11
	mul_s	$5, $f11, $f19
	.loc	1 230 16	#@in 11
	mul_s	$8, $f13, $f19
.trax_main.54:
	.loc	1 81 13	#@in 59
	c_olt_s	$9, $zero
	bc1t	.trax_main.57
	lw	$f10, 0($sp)
.trax_main.56:
	FPMIN	$f10, $4, $9
.trax_main.57:
	mul	$f8, $f8, $6
	.loc	1 235 16	#@in 9
	addu	$9, $2, $f8
	.loc	1 236 5	#@in 9
	STORE	$9, $f10, 0
	.loc	1 81 13	#@in 60
	c_olt_s	$5, $zero
	bc1t	.trax_main.60
	lw	$10, 0($sp)
.trax_main.59:
	FPMIN	$10, $4, $5
.trax_main.60:
	.loc	1 237 5	#@in 9
	STORE	$9, $10, 1
	.loc	1 81 13	#@in 10
	c_olt_s	$8, $zero
	bc1t	.trax_main.63
	lw	$5, 0($sp)
.trax_main.62:
	FPMIN	$5, $4, $8
.trax_main.63:
	.loc	1 238 5	#@in 9
	STORE	$9, $5, 2
	.loc	1 250 67
	ATOMIC_INC	$f8, $zero
	.loc	1 250 36
	slt	$5, $f8, $3
	bnez	$5, .trax_main.3
	nop
.trax_main.66:
	jr	$ra
	addiu	$sp, $sp, 40
.TRaX_INIT:
