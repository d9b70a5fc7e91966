//! traxsim
