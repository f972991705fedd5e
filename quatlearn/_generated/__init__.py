"""Code generated from quatlearn.derive by quatlearn.codegen; do not edit (run `quatlearn codegen`)."""
