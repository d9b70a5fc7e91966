# raycast.s: a brute-force ray caster written by hand in TRaX assembly.
# Pinhole camera from the 34-word camera record, every triangle tested for every ray
# (Moller-Trumbore), Lambertian shading from the point light with a hard shadow ray, and an
# ambient term:  colour = Kd * (0.2 + 0.8 * max(0, n.l) * visible),  clamped to [0, 1].
# Rays that miss get the background colour (header word 11).
# Run: traxsim kernels/handwritten/raycast.s            (the built-in Cornell box)
#
# Registers kept across the pixel loop:
#   $8 width  $9 height  $10 pixels  $11 framebuffer  $13 triangles  $14 triangle count
#   $15 materials  $17 background  $18-$20 camera V  $21-$23 light  $24 1.0f
#   $f20 epsilon  $f21 width (float)  $f22 height (float)  $f23-$f25 eye  $f26-$f28 gaze
#   $f29-$f31 camera U  $fp main's return address
# The subroutine ISECT clobbers $2-$7 and $f6-$f19.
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
main:
	move	$fp, $ra
	LOAD	$8, $zero, 1
	LOAD	$9, $zero, 4
	mul	$10, $8, $9
	LOAD	$11, $zero, 7
	LOAD	$12, $zero, 10		# camera
	LOAD	$13, $zero, 28
	LOAD	$14, $zero, 29
	LOAD	$15, $zero, 9
	LOAD	$16, $zero, 12		# light
	LOAD	$17, $zero, 11
	LOAD	$f20, $zero, 18
	mtc1	$8, $f21
	cvt_s_w	$f21, $f21
	mtc1	$9, $f22
	cvt_s_w	$f22, $f22
	LOAD	$f23, $12, 0
	LOAD	$f24, $12, 1
	LOAD	$f25, $12, 2
	LOAD	$f26, $12, 12
	LOAD	$f27, $12, 13
	LOAD	$f28, $12, 14
	LOAD	$f29, $12, 15
	LOAD	$f30, $12, 16
	LOAD	$f31, $12, 17
	LOAD	$18, $12, 18
	LOAD	$19, $12, 19
	LOAD	$20, $12, 20
	LOAD	$21, $16, 0
	LOAD	$22, $16, 1
	LOAD	$23, $16, 2
	LOADIMM	$24, 1065353216	# 1.0f
$PIXEL:
	ATOMIC_INC	$26, $zero
	slt	$1, $26, $10
	beqz	$1, $FINISH
	nop
	div	$zero, $26, $8
	mflo	$2			# row y
	mfhi	$3			# column x
	# px = (x + 0.5) * 2 / width - 1, py likewise
	LOADIMM	$25, 1056964608	# 0.5f
	mtc1	$3, $f7
	cvt_s_w	$f7, $f7
	add_s	$f7, $f7, $25
	add_s	$f7, $f7, $f7
	div_s	$f7, $f7, $f21
	sub_s	$f7, $f7, $24
	mtc1	$2, $f8
	cvt_s_w	$f8, $f8
	add_s	$f8, $f8, $25
	add_s	$f8, $f8, $f8
	div_s	$f8, $f8, $f22
	sub_s	$f8, $f8, $24
	# direction = gaze + px * U + py * V
	mul_s	$f3, $f7, $f29
	add_s	$f3, $f26, $f3
	mul_s	$f9, $f8, $18
	add_s	$f3, $f3, $f9
	mul_s	$f4, $f7, $f30
	add_s	$f4, $f27, $f4
	mul_s	$f9, $f8, $19
	add_s	$f4, $f4, $f9
	mul_s	$f5, $f7, $f31
	add_s	$f5, $f28, $f5
	mul_s	$f9, $f8, $20
	add_s	$f5, $f5, $f9
	mov_s	$f0, $f23
	mov_s	$f1, $f24
	mov_s	$f2, $f25
	jal	ISECT
	LOADIMM	$f6, 1900671690	# (delay slot) tmax = 1e30
	sll	$27, $26, 1
	addu	$27, $27, $26
	bltz	$2, $MISS
	addu	$27, $27, $11		# (delay slot) fb + 3 * pixel
	move	$12, $2			# the hit triangle
	# hit point P = eye + t * direction
	mul_s	$f9, $f6, $f3
	add_s	$f0, $f0, $f9
	mul_s	$f9, $f6, $f4
	add_s	$f1, $f1, $f9
	mul_s	$f9, $f6, $f5
	add_s	$f2, $f2, $f9
	# geometric normal n = normalise((p1 - p0) x (p2 - p0)), facing the ray
	LOAD	$f7, $12, 0
	LOAD	$f8, $12, 1
	LOAD	$f9, $12, 2
	LOAD	$f10, $12, 3
	LOAD	$f11, $12, 4
	LOAD	$f12, $12, 5
	LOAD	$f13, $12, 6
	LOAD	$f14, $12, 7
	LOAD	$f15, $12, 8
	sub_s	$f10, $f10, $f7
	sub_s	$f11, $f11, $f8
	sub_s	$f12, $f12, $f9
	sub_s	$f13, $f13, $f7
	sub_s	$f14, $f14, $f8
	sub_s	$f15, $f15, $f9
	mul_s	$f16, $f11, $f15
	mul_s	$f19, $f12, $f14
	sub_s	$f16, $f16, $f19
	mul_s	$f17, $f12, $f13
	mul_s	$f19, $f10, $f15
	sub_s	$f17, $f17, $f19
	mul_s	$f18, $f10, $f14
	mul_s	$f19, $f11, $f13
	sub_s	$f18, $f18, $f19
	mul_s	$f19, $f16, $f16
	mul_s	$f9, $f17, $f17
	add_s	$f19, $f19, $f9
	mul_s	$f9, $f18, $f18
	add_s	$f19, $f19, $f9
	FPINVSQRT	$f19, $f19
	mul_s	$f16, $f16, $f19
	mul_s	$f17, $f17, $f19
	mul_s	$f18, $f18, $f19
	mul_s	$f19, $f16, $f3
	mul_s	$f9, $f17, $f4
	add_s	$f19, $f19, $f9
	mul_s	$f9, $f18, $f5
	add_s	$f19, $f19, $f9
	c_olt_s	$zero, $f19
	bc1f	$FACING
	nop
	neg_s	$f16, $f16
	neg_s	$f17, $f17
	neg_s	$f18, $f18
$FACING:
	# l = light - P, normalised; $f6 = distance to the light
	sub_s	$f3, $21, $f0
	sub_s	$f4, $22, $f1
	sub_s	$f5, $23, $f2
	mul_s	$f6, $f3, $f3
	mul_s	$f9, $f4, $f4
	add_s	$f6, $f6, $f9
	mul_s	$f9, $f5, $f5
	add_s	$f6, $f6, $f9
	FPINVSQRT	$f9, $f6
	mul_s	$f6, $f6, $f9
	mul_s	$f3, $f3, $f9
	mul_s	$f4, $f4, $f9
	mul_s	$f5, $f5, $f9
	# n.l, clamped at 0, kept in $16
	mul_s	$16, $f16, $f3
	mul_s	$f9, $f17, $f4
	add_s	$16, $16, $f9
	mul_s	$f9, $f18, $f5
	add_s	$16, $16, $f9
	FPMAX	$16, $16, $zero
	# shadow ray from P + 0.01 n towards the light
	LOADIMM	$25, 1008981770	# 0.01f
	mul_s	$f9, $f16, $25
	add_s	$f0, $f0, $f9
	mul_s	$f9, $f17, $25
	add_s	$f1, $f1, $f9
	mul_s	$f9, $f18, $25
	jal	ISECT
	add_s	$f2, $f2, $f9		# (delay slot)
	bltz	$2, $LIT
	nop
	move	$16, $zero		# in shadow: n.l counts as 0
$LIT:
	# shade = 0.2 + 0.8 * n.l;  colour = Kd * shade
	LOADIMM	$25, 1061997773	# 0.8f
	mul_s	$16, $16, $25
	LOADIMM	$25, 1045220557	# 0.2f
	add_s	$16, $16, $25
	LOAD	$3, $12, 10		# material id
	addiu	$4, $zero, 25
	mul	$3, $3, $4
	addu	$3, $3, $15
	LOAD	$f7, $3, 4
	LOAD	$f8, $3, 5
	LOAD	$f9, $3, 6
	mul_s	$f7, $f7, $16
	mul_s	$f8, $f8, $16
	j	$STORE
	mul_s	$f9, $f9, $16		# (delay slot)
$MISS:
	LOAD	$f7, $17, 0
	LOAD	$f8, $17, 1
	LOAD	$f9, $17, 2
$STORE:
	FPMIN	$f7, $f7, $24
	FPMAX	$f7, $f7, $zero
	FPMIN	$f8, $f8, $24
	FPMAX	$f8, $f8, $zero
	FPMIN	$f9, $f9, $24
	FPMAX	$f9, $f9, $zero
	STORE	$27, $f7, 0
	STORE	$27, $f8, 1
	j	$PIXEL
	STORE	$27, $f9, 2		# (delay slot)
$FINISH:
	jr	$fp
	nop

# ISECT: closest hit of the ray origin ($f0 $f1 $f2), direction ($f3 $f4 $f5) with every
# triangle, for epsilon < t < $f6. Returns the triangle's address in $2 (-1 for none) and its
# distance in $f6. Moller-Trumbore with e1 = p1 - p0, e2 = p2 - p0.
ISECT:
	move	$3, $13
	move	$4, $14
	beqz	$4, $IDONE
	addiu	$2, $zero, -1		# (delay slot)
$ILOOP:
	LOAD	$f7, $3, 0
	LOAD	$f8, $3, 1
	LOAD	$f9, $3, 2
	LOAD	$f10, $3, 3
	LOAD	$f11, $3, 4
	LOAD	$f12, $3, 5
	LOAD	$f13, $3, 6
	LOAD	$f14, $3, 7
	LOAD	$f15, $3, 8
	sub_s	$f10, $f10, $f7
	sub_s	$f11, $f11, $f8
	sub_s	$f12, $f12, $f9
	sub_s	$f13, $f13, $f7
	sub_s	$f14, $f14, $f8
	sub_s	$f15, $f15, $f9
	# pvec = d x e2
	mul_s	$f16, $f4, $f15
	mul_s	$f19, $f5, $f14
	sub_s	$f16, $f16, $f19
	mul_s	$f17, $f5, $f13
	mul_s	$f19, $f3, $f15
	sub_s	$f17, $f17, $f19
	mul_s	$f18, $f3, $f14
	mul_s	$f19, $f4, $f13
	sub_s	$f18, $f18, $f19
	# det = e1 . pvec
	mul_s	$f19, $f10, $f16
	mul_s	$5, $f11, $f17
	add_s	$f19, $f19, $5
	mul_s	$5, $f12, $f18
	add_s	$f19, $f19, $5
	c_eq_s	$f19, $zero
	bc1t	$INEXT
	nop
	FPINV	$f19, $f19
	# tvec = o - p0;  u = tvec . pvec / det
	sub_s	$f7, $f0, $f7
	sub_s	$f8, $f1, $f8
	sub_s	$f9, $f2, $f9
	mul_s	$5, $f7, $f16
	mul_s	$6, $f8, $f17
	add_s	$5, $5, $6
	mul_s	$6, $f9, $f18
	add_s	$5, $5, $6
	mul_s	$5, $5, $f19
	c_olt_s	$5, $zero
	bc1t	$INEXT
	nop
	c_olt_s	$24, $5
	bc1t	$INEXT
	nop
	# qvec = tvec x e1;  v = d . qvec / det
	mul_s	$f16, $f8, $f12
	mul_s	$6, $f9, $f11
	sub_s	$f16, $f16, $6
	mul_s	$f17, $f9, $f10
	mul_s	$6, $f7, $f12
	sub_s	$f17, $f17, $6
	mul_s	$f18, $f7, $f11
	mul_s	$6, $f8, $f10
	sub_s	$f18, $f18, $6
	mul_s	$6, $f3, $f16
	mul_s	$7, $f4, $f17
	add_s	$6, $6, $7
	mul_s	$7, $f5, $f18
	add_s	$6, $6, $7
	mul_s	$6, $6, $f19
	c_olt_s	$6, $zero
	bc1t	$INEXT
	add_s	$7, $5, $6		# (delay slot) u + v
	c_olt_s	$24, $7
	bc1t	$INEXT
	nop
	# t = e2 . qvec / det, accepted if epsilon < t < tmax
	mul_s	$7, $f13, $f16
	mul_s	$5, $f14, $f17
	add_s	$7, $7, $5
	mul_s	$5, $f15, $f18
	add_s	$7, $7, $5
	mul_s	$7, $7, $f19
	c_ole_s	$7, $f20
	bc1t	$INEXT
	nop
	c_olt_s	$7, $f6
	bc1f	$INEXT
	nop
	mov_s	$f6, $7
	move	$2, $3
$INEXT:
	addiu	$4, $4, -1
	bnez	$4, $ILOOP
	addiu	$3, $3, 11		# (delay slot) next triangle
$IDONE:
	jr	$ra
	nop
.TRaX_INIT:
