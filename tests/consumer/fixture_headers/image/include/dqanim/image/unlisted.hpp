#pragma once
// A header under include/ that the list leaves out (check_installed_headers.py names it).
