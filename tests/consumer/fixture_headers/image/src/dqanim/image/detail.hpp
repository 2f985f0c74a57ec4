#pragma once
// An internal header.
