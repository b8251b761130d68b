# Sourced by the bench scripts: find_mesh NAME prints the path of the mesh
# NAME in data/cgal (the set-up's CGAL meshes) or ../shared, nothing when it
# is in neither. Run from the repository's root.
find_mesh() {
  for d in data/cgal/data/meshes ../shared/data/meshes; do
    [ -f "$d/$1" ] && { echo "$d/$1"; return; }
  done
}
