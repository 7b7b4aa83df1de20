duration_s: ten
