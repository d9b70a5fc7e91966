pub mod raycast_ref;
