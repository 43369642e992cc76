// The one place where the single-file image libraries (stb_image for reading textures
// and images, stb_image_write for PNG output) are compiled. Every other file includes
// their headers only. Built as its own library (raylab_stb) without our warning flags,
// since this code is not ours.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
